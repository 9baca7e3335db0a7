// Reads rotation matrices (9 numbers, row-major, one per line) from standard input and prints
// "SEQ a1 a2 a3 lock" in degrees for all 12 sequences; used by euler_scipy_oracle.py.
#include <cstdio>
#include <iostream>

#include "core/geometry/euler.h"

int main() {
  Eigen::Matrix3d R;
  while (std::cin >> R(0, 0) >> R(0, 1) >> R(0, 2) >> R(1, 0) >> R(1, 1) >> R(1, 2) >> R(2, 0) >>
         R(2, 1) >> R(2, 2)) {
    for (const auto& seq : romscope::allEulerSequences()) {
      const auto e = romscope::decomposeEuler(R, seq);
      const Eigen::Vector3d d = e.deg();
      std::printf("%s %.17g %.17g %.17g %d\n", seq.name().c_str(), d[0], d[1], d[2],
                  e.gimbal_lock ? 1 : 0);
    }
  }
  return 0;
}
