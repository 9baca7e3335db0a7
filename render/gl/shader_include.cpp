#include <string>

#include "core/error/error.h"
#include "render/gl/shader_sources.h"

namespace romscope::render {
namespace {

constexpr int kMaxIncludeDepth = 8;

std::string expand(std::string_view name, int depth) {
  if (depth > kMaxIncludeDepth) {
    // the shaders are embedded in the binary: a cycle or a deep chain is a bug in assets/shaders
    throw Error(ErrorKind::Internal, "shader " + std::string(name),
                "#include nested deeper than " + std::to_string(kMaxIncludeDepth) +
                    " levels (an include cycle in assets/shaders?)");
  }
  const std::string_view text = shaderSource(name);
  std::string out;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(begin, end - begin);
    constexpr std::string_view kInclude = "#include \"";
    if (line.starts_with(kInclude) && line.size() > kInclude.size() + 1 && line.back() == '"') {
      out += expand(line.substr(kInclude.size(), line.size() - kInclude.size() - 1), depth + 1);
    } else {
      out += line;
      out += '\n';
    }
    begin = end + 1;
  }
  return out;
}

}  // namespace

std::string expandedShaderSource(std::string_view name) {
  return expand(name, 0);
}

}  // namespace romscope::render
