// Small shader helpers: compile and link a GLSL 3.30 core program, or throw with the log.
#pragma once

#include "gl/gl.h"

namespace rad {

// Compiles and links a vertex + fragment program; throws GlContextError with the info log.
GLuint compileProgram(const char* vertexSource, const char* fragmentSource, const char* name);

} // namespace rad
