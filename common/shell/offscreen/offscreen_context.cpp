// The OSMesa provider of shell/common/headless.h: an OpenGL 3.3 core context drawing into a
// buffer in memory, no display needed.
#include "shell/common/headless.h"

#include "gl/debug_output.h"
#include "gl/default_framebuffer.h"
#include "gl/gl.h"

#include <GL/osmesa.h>

#include <string>
#include <vector>

namespace rad {

namespace {

constexpr int osmesaMaxSize = 16384; // OSMesa's limit per side

void checkSize(int w, int h) {
    if (w <= 0 || h <= 0 || w > osmesaMaxSize || h > osmesaMaxSize)
        throw GlContextError("offscreen context: size " + std::to_string(w) + "x" +
                             std::to_string(h) + " is outside 1.." + std::to_string(osmesaMaxSize));
}

class OffscreenContext final : public HeadlessContext {
  public:
    OffscreenContext(int width, int height) {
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
        context_ = OSMesaCreateContextAttribs(attribs, nullptr);
        if (!context_)
            throw GlContextError(
                "offscreen context: OSMesa could not create an OpenGL 3.3 core context");
        resize(width, height);
        info_ = verifyContext("offscreen context (OSMesa)");
        enableGlDebugOutput();
    }
    ~OffscreenContext() override {
        if (context_) OSMesaDestroyContext(context_);
    }
    OffscreenContext(const OffscreenContext&) = delete;
    OffscreenContext& operator=(const OffscreenContext&) = delete;

    void resize(int width, int height) override {
        checkSize(width, height);
        buffer_.assign(size_t(width) * size_t(height) * 4, 0);
        if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height))
            throw GlContextError("offscreen context: OSMesaMakeCurrent failed");
        width_ = width;
        height_ = height;
        glViewport(0, 0, width, height);
    }

    Image8 readPixels() const override {
        Image8 img(width_, height_);
        bindDefaultFramebuffer();
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
        img.flipRows();
        return img;
    }

    int width() const override { return width_; }
    int height() const override { return height_; }
    const GlInfo& info() const override { return info_; }

  private:
    OSMesaContext context_ = nullptr;
    std::vector<unsigned char> buffer_; // RGBA, bottom row first (OSMesa's Y-up default)
    int width_ = 0, height_ = 0;
    GlInfo info_;
};

} // namespace

std::unique_ptr<HeadlessContext> makeHeadlessContext(int width, int height) {
    return std::make_unique<OffscreenContext>(width, height);
}

int maxHeadlessSize() {
    return osmesaMaxSize;
}

std::string headlessDevices() {
    const auto context = makeHeadlessContext(1, 1);
    return "OSMesa build: one software device (" + context->info().vendor + ", " +
           context->info().renderer + "); an EGL build lists the GPUs\n";
}

} // namespace rad
