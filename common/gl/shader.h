// Small shader helpers: compile and link a program, or throw with the log. Shader texts are
// written without a #version line: compileProgram puts glslHeader() before each, GLSL 3.30 core
// on desktop OpenGL or GLSL ES 3.00 with its precisions on WebGL2 (gl/gl.h's RAD_GLES), so one
// text serves both. A text that needs to differ tests GL_ES, which GLSL ES defines.
#pragma once

#include "gl/gl.h"

namespace rad {

// The first lines of every shader of this build.
const char* glslHeader();

// Compiles and links a vertex + fragment program; throws GlContextError with the info log.
GLuint compileProgram(const char* vertexSource, const char* fragmentSource, const char* name);

} // namespace rad
