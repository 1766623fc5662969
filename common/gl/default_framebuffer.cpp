// The context's own draw target, rebound when a target of the GL layer is left.
#include "gl/default_framebuffer.h"

namespace rad {

namespace {
GLuint currentDefault = 0; // one current context per program
} // namespace

GLuint defaultFramebuffer() {
    return currentDefault;
}

void setDefaultFramebuffer(GLuint framebuffer) {
    currentDefault = framebuffer;
}

void bindDefaultFramebuffer() {
    glBindFramebuffer(GL_FRAMEBUFFER, currentDefault);
}

} // namespace rad
