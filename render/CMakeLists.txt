# render/: everything that knows MD5, GL or ImGui drawing. One static library per folder
# (alias romscope::<folder>), built like core's.
#   humanoid/  the MD5 humanoid: generator, assimp loader, posing from joint angles, CPU skinning
#   gl/        OpenGL 3.3: shaders, offscreen targets, PNG, the GPU-skinned humanoid scene
#   plot/      ImGui draw-list widgets: ring-buffer strip charts, the 3D marker view
#   report/    files for people (cairo, pango): the history plot, the PDF exam report

add_subdirectory(humanoid)
add_subdirectory(gl)
add_subdirectory(plot)
add_subdirectory(report)
