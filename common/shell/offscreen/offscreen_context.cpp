// The OSMesa provider of shell/common/headless.h: an OpenGL 3.3 core context drawing into a
// buffer in memory, no display needed. Built twice (common/CMakeLists.txt): linked with libOSMesa
// (the tests, the demos' twins), or, for the command line, with RAD_OSMESA_DLOPEN naming the
// library that the first context opens (RTLD_GLOBAL: the program's gl* and OSMesa* calls, left
// unbound at link time, then bind to it lazily), so that a run drawing nothing never loads
// OSMesa and LLVM (0.3 s and 50 MiB of start-up). Still one provider per program.
#include "shell/common/headless.h"

#include "gl/debug_output.h"
#include "gl/default_framebuffer.h"
#include "gl/gl.h"

#include <GL/osmesa.h>

#ifdef RAD_OSMESA_DLOPEN
#include <dlfcn.h>
#endif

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

// Opens libOSMesa once, before the first GL or OSMesa call of the program (a no-op when it is
// linked).
void openProvider() {
#ifdef RAD_OSMESA_DLOPEN
    static const std::string problem = [] {
        if (dlopen(RAD_OSMESA_DLOPEN, RTLD_NOW | RTLD_GLOBAL)) return std::string();
        const char* why = dlerror();
        return std::string(why ? why : RAD_OSMESA_DLOPEN);
    }();
    if (!problem.empty()) throw GlContextError("offscreen context: cannot open OSMesa: " + problem);
#endif
}

} // namespace

std::unique_ptr<HeadlessContext> makeHeadlessContext(int width, int height) {
    openProvider();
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
