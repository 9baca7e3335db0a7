// render/gl's failures are romscope::Errors of the display kind (docs/errors.md), so the one
// command guard prints them with the shader's name and exits 1 like every other display failure.
#include <string>

#include <doctest/doctest.h>

#include "core/error/error.h"
#include "gl_test_support.h"
#include "render/gl/gl_objects.h"

namespace romscope::render {
namespace {

using test::glContext;

// The error a shader program built from stages ends with; fails the test when there is none.
Error programError(const std::vector<ShaderStage>& stages) {
  try {
    ShaderProgram program(stages);
  } catch (const Error& e) {
    return e;
  }
  FAIL("the shader program was built");
  return Error(ErrorKind::Internal, "not reached");
}

TEST_CASE("a shader the driver cannot compile is a display error naming the shader") {
  glContext();
  const Error e = programError(
      {{GL_VERTEX_SHADER, "#version 330 core\nvoid main() { gl_Position = no_such_value; }\n",
        "broken.vert"}});
  CHECK(e.kind() == ErrorKind::Display);
  CHECK(e.source() == "shader broken.vert");
  CHECK(std::string(e.what()).find("cannot compile") != std::string::npos);
  CHECK(std::string(e.what()).find("no_such_value") != std::string::npos);  // the driver's log
}

TEST_CASE("shaders that do not link are a display error naming every stage") {
  glContext();
  const Error e = programError({{GL_VERTEX_SHADER,
                                 "#version 330 core\nout vec2 v;\n"
                                 "void main() { v = vec2(1); gl_Position = vec4(0); }\n",
                                 "a.vert"},
                                {GL_FRAGMENT_SHADER,
                                 "#version 330 core\nin vec3 v;\nout vec4 c;\n"
                                 "void main() { c = vec4(v, 1); }\n",
                                 "b.frag"}});
  CHECK(e.kind() == ErrorKind::Display);
  CHECK(e.source() == "shader program a.vert + b.frag");
  CHECK(std::string(e.what()).find("cannot link") != std::string::npos);
}

}  // namespace
}  // namespace romscope::render
