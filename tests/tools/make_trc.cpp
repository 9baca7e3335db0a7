// romscope_make_trc: writes a synthetic labeled TRC for timing `romscope analyze`: two 3-marker
// carriers ("proximal", "distal") at 60 Hz, still for 2 s, then flexing through 0–120° every 4 s,
// with 0.25 mm 3D RMS noise.  Usage: romscope_make_trc FRAMES OUT.trc
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include <Eigen/Geometry>

#include "core/geometry/rotation.h"
#include "core/io/input_error.h"
#include "core/io/trc.h"

int main(int argc, char** argv) {
  using namespace romscope;
  if (argc != 3) {
    std::fprintf(stderr, "usage: romscope_make_trc FRAMES OUT.trc\n");
    return 2;
  }
  const long frames = std::strtol(argv[1], nullptr, 10);
  if (frames < 1) {
    std::fprintf(stderr, "romscope_make_trc: FRAMES must be ≥ 1\n");
    return 2;
  }
  const Eigen::Vector3d prox[3] = {{0, 0, 0}, {90, 0, 0}, {25, 70, 0}};
  const Eigen::Vector3d dist[3] = {{0, 0, 0}, {80, 0, 0}, {-20, 65, 0}};  // carrier frame = axes
  TrcData t;
  t.labels = {"proximal_1", "proximal_2", "proximal_3", "distal_1", "distal_2", "distal_3"};
  t.frame_numbers.reserve(static_cast<std::size_t>(frames));
  t.times_s.reserve(static_cast<std::size_t>(frames));
  t.coords_mm.reserve(static_cast<std::size_t>(frames) * 18);
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0, 0.25 / std::sqrt(3.0));
  for (long f = 0; f < frames; ++f) {
    const double time = static_cast<double>(f) / 60.0;
    const double moving = std::max(0.0, time - 2.0);  // still for the first 2 s (neutral)
    const double flex = 60.0 * (1 - std::cos(2 * kPi * moving / 4.0)) * kRadPerDeg;
    const Eigen::Matrix3d Rp =
        Eigen::AngleAxisd(0.2 * std::sin(moving), Eigen::Vector3d::UnitY()).matrix();
    const Eigen::Matrix3d Rd = Rp * Eigen::AngleAxisd(flex, Eigen::Vector3d::UnitZ()).matrix();
    t.frame_numbers.push_back(f + 1);
    t.times_s.push_back(time);
    for (int c = 0; c < 2; ++c)
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d local =
            c == 0 ? Eigen::Vector3d(Rp * prox[i])
                   : Eigen::Vector3d(Rd * dist[i] + Eigen::Vector3d(0, -250, 0));
        const Eigen::Vector3d p =
            local + Eigen::Vector3d(50, 0, -1500) + Eigen::Vector3d(n(rng), n(rng), n(rng));
        for (int k = 0; k < 3; ++k) t.coords_mm.push_back(p[k]);
      }
  }
  try {
    writeTrc(argv[2], t);
  } catch (const InputError& e) {
    std::fprintf(stderr, "romscope_make_trc: %s\n", e.what());
    return 1;
  }
  return 0;
}
