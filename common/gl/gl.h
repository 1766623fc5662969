// The one place that includes the OpenGL headers. The GL layer calls core-profile 3.3 functions
// directly (GL_GLEXT_PROTOTYPES); the provider that each program links (libGL for a window,
// libOSMesa or libOpenGL + libEGL offscreen) resolves them. Never link both into one program
// (docs/DESIGN.md §5).
//
// The web build (emscripten, WebGL2) sees OpenGL ES 3.0 instead, almost the same API: RAD_GLES is
// 1 there, and the few places that differ test it (the hemicube's triangle ids, the integer
// read-back, the debug callback); shaders get their GLSL ES header from gl/shader.h.
#pragma once

#if defined(__EMSCRIPTEN__)
#define RAD_GLES 1
#include <GLES3/gl3.h>
#else
#define RAD_GLES 0
#include <GL/gl.h>
#include <GL/glext.h>
#endif
