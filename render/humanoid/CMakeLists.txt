# romscope::humanoid — the MD5 humanoid: procedural md5mesh generator, assimp loader, posing from
# joint angles and the CPU skinning reference.
romscope_library(humanoid
  SOURCES skeleton.cpp implicit_body.cpp body_plan.cpp iso_surface.cpp md5_weights.cpp md5_body.cpp
          md5_generator.cpp
          md5_load.cpp skinned_mesh.cpp pose.cpp cpu_skinning.cpp landmark_anchor.cpp
  DEPS glm::glm romscope::error romscope::joints romscope::geometry
  PRIVATE_DEPS assimp::assimp)

# romscope_make_humanoid <out.md5mesh>: regenerates assets/humanoid.md5mesh
add_executable(romscope_make_humanoid make_humanoid_main.cpp)
target_link_libraries(romscope_make_humanoid PRIVATE romscope::humanoid)
romscope_warnings(romscope_make_humanoid)
