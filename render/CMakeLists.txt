# render/: everything that knows MD5, GL or ImGui drawing. One static library per folder
# (alias romscope::<folder>), built like core's.
#   humanoid/  the MD5 humanoid: generator, assimp loader, posing from joint angles, CPU skinning
#   gl/        OpenGL 3.3: shaders, offscreen targets, PNG, the GPU-skinned humanoid scene
#   plot/      ImGui draw-list widgets: ring-buffer strip charts, the 3D marker view
function(romscope_render_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(romscope_${name} STATIC ${ARG_SOURCES})
  add_library(romscope::${name} ALIAS romscope_${name})
  target_include_directories(romscope_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(romscope_${name} PUBLIC ${ARG_DEPS})
  romscope_warnings(romscope_${name})
endfunction()

add_subdirectory(humanoid)
add_subdirectory(gl)
add_subdirectory(plot)
