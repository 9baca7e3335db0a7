#pragma once
// The GLSL files of assets/shaders/, embedded at build time (render/gl/CMakeLists.txt) so the
// binary does not depend on the working directory.
#include <string>
#include <string_view>
#include <vector>

namespace romscope::render {

// The file's text as written; throws std::out_of_range for an unknown name.
std::string_view shaderSource(std::string_view name);
// Every embedded file name, sorted.
std::vector<std::string_view> shaderNames();
// shaderSource with each line `#include "other.glsl"` replaced by that file (recursively, at most
// 8 deep). GLSL has no include of its own; this lets the draw and capture programs share code.
std::string expandedShaderSource(std::string_view name);

}  // namespace romscope::render
