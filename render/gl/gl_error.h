#pragma once
// GL error reporting: GL keeps errors in sticky flags until glGetError reads them.
#include <string>

namespace romscope::render {

// Drains every pending GL error into "GL_INVALID_ENUM, GL_INVALID_OPERATION"; "" when none.
std::string glErrors();
// Throws std::runtime_error("<where>: GL_…") when any GL error is pending.
void checkGl(const char* where);

}  // namespace romscope::render
