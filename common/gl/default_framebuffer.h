// The framebuffer a context draws into when no target of the GL layer is bound: 0 for a window
// and for OSMesa, the shell's own framebuffer object for EGL (a surfaceless context has no
// storage behind framebuffer 0). The shell sets it when it makes its context current; the GL
// layer binds defaultFramebuffer() wherever it leaves a target of its own.
#pragma once

#include "gl/gl.h"

namespace rad {

// The framebuffer the current context presents or reads back, 0 unless a shell set another.
GLuint defaultFramebuffer();

// Set by the shell that made its context current (the EGL shell: its colour + depth FBO).
void setDefaultFramebuffer(GLuint framebuffer);

// Binds defaultFramebuffer() to GL_FRAMEBUFFER (draw and read).
void bindDefaultFramebuffer();

} // namespace rad
