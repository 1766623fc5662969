// The one place that includes the OpenGL headers. The GL layer calls core-profile 3.3 functions
// directly (GL_GLEXT_PROTOTYPES); the provider that each program links (libGL for a window,
// libOSMesa or libOpenGL + libEGL offscreen) resolves them. Never link both into one program
// (docs/DESIGN.md §5).
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>
