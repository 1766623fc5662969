#include "shell/offscreen/offscreen_context.h"

#include "gl/debug_output.h"
#include "gl/gl.h"

#include <GL/osmesa.h>

#include <cstring>
#include <vector>

namespace rad {

struct OffscreenContext::Impl {
    OSMesaContext context = nullptr;
    std::vector<unsigned char> buffer; // RGBA, bottom row first (OSMesa's Y-up default)
};

static void checkSize(int w, int h) {
    if (w <= 0 || h <= 0 || w > OffscreenContext::maxSize || h > OffscreenContext::maxSize)
        throw GlContextError("offscreen context: size " + std::to_string(w) + "x" + std::to_string(h) +
                             " is outside 1.." + std::to_string(OffscreenContext::maxSize));
}

OffscreenContext::OffscreenContext(int width, int height) : impl_(std::make_unique<Impl>()) {
    checkSize(width, height);
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_STENCIL_BITS,
                           8,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    impl_->context = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!impl_->context)
        throw GlContextError("offscreen context: OSMesa could not create an OpenGL 3.3 core context");
    resize(width, height);
    info_ = verifyContext("offscreen context (OSMesa)");
    enableGlDebugOutput();
}

OffscreenContext::~OffscreenContext() {
    if (impl_ && impl_->context) OSMesaDestroyContext(impl_->context);
}

void OffscreenContext::resize(int width, int height) {
    checkSize(width, height);
    impl_->buffer.assign(size_t(width) * size_t(height) * 4, 0);
    if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, width, height))
        throw GlContextError("offscreen context: OSMesaMakeCurrent failed");
    width_ = width;
    height_ = height;
    glViewport(0, 0, width, height);
}

Image8 OffscreenContext::readPixels() const {
    Image8 img(width_, height_);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
    img.flipRows();
    return img;
}

} // namespace rad
