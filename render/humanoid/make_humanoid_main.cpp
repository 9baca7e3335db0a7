// romscope_make_humanoid <out.md5mesh>: writes the procedural humanoid (assets/humanoid.md5mesh).
#include <cstdio>
#include <exception>

#include "render/humanoid/md5_generator.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <out.md5mesh>\n",
                 argc > 0 ? argv[0] : "romscope_make_humanoid");
    return 2;
  }
  try {
    romscope::render::writeHumanoidMd5(argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "romscope_make_humanoid: %s\n", e.what());
    return 1;
  }
  return 0;
}
