// The framebuffer a context draws into when no target of the GL layer is bound: 0 for a window,
// for OSMesa and for an EGL pbuffer; the EGL shell's own framebuffer object where it has no
// pbuffer (a surfaceless context has no storage behind framebuffer 0). The shell sets it when it
// makes its context current or resizes it; the GL layer binds defaultFramebuffer() wherever it
// leaves a target of its own.
#pragma once

#include "gl/gl.h"

namespace rad {

// The framebuffer the current context presents or reads back, 0 unless a shell set another.
GLuint defaultFramebuffer();

// Set by the shell that made its context current (the EGL shell: 0 on its pbuffer, else its
// colour + depth FBO).
void setDefaultFramebuffer(GLuint framebuffer);

// Binds defaultFramebuffer() to GL_FRAMEBUFFER (draw and read).
void bindDefaultFramebuffer();

} // namespace rad
