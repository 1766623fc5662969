// The EGL provider of shell/common/headless.h: an OpenGL 3.3 core context with no window and no
// pbuffer, drawing into a framebuffer object of its own. The display comes from the device
// platform (a GPU, no X server) or Mesa's surfaceless platform (llvmpipe), chosen at run time;
// RAD_EGL_DEVICE=N picks the Nth EGL device.
#include "shell/common/headless.h"

#include "gl/debug_output.h"
#include "gl/default_framebuffer.h"
#include "gl/gl.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace rad {

namespace {

constexpr int eglMaxSize = 16384; // the side every provider of the suite takes

void checkSize(int w, int h) {
    if (w <= 0 || h <= 0 || w > eglMaxSize || h > eglMaxSize)
        throw GlContextError("offscreen context: size " + std::to_string(w) + "x" +
                             std::to_string(h) + " is outside 1.." + std::to_string(eglMaxSize));
}

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    const size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

template <class F> F eglFunction(const char* name) {
    return reinterpret_cast<F>(eglGetProcAddress(name));
}

// One display to try: the platform, its native handle and a name for messages
struct Candidate {
    EGLenum platform;
    void* native;
    std::string name;
};

// The EGL devices, or none where the device platform is missing
std::vector<EGLDeviceEXT> queryDevices(const char* clientExtensions) {
    if (!hasExtension(clientExtensions, "EGL_EXT_device_enumeration") &&
        !hasExtension(clientExtensions, "EGL_EXT_device_base"))
        return {};
    auto queryDevicesExt = eglFunction<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
    EGLint count = 0;
    if (!queryDevicesExt || !queryDevicesExt(0, nullptr, &count) || count <= 0) return {};
    std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count));
    if (!queryDevicesExt(count, devices.data(), &count)) return {};
    devices.resize(size_t(count));
    return devices;
}

bool isSoftwareDevice(EGLDeviceEXT device) {
    auto queryString = eglFunction<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
    return queryString &&
           hasExtension(queryString(device, EGL_EXTENSIONS), "EGL_MESA_device_software");
}

// The displays in the order they are tried: RAD_EGL_DEVICE alone when set; otherwise the GPUs,
// then Mesa's surfaceless platform, then software devices
std::vector<Candidate> candidates() {
    const char* ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    const bool devicePlatform = hasExtension(ext, "EGL_EXT_platform_device");
    const std::vector<EGLDeviceEXT> devices =
        devicePlatform ? queryDevices(ext) : std::vector<EGLDeviceEXT>{};
    if (const char* env = std::getenv("RAD_EGL_DEVICE"); env && *env) {
        char* end = nullptr;
        const long n = std::strtol(env, &end, 10);
        if (*end != '\0' || n < 0 || size_t(n) >= devices.size())
            throw GlContextError("offscreen context (EGL): RAD_EGL_DEVICE=" + std::string(env) +
                                 " names no device (" + std::to_string(devices.size()) +
                                 " EGL devices, numbered from 0)");
        return {{EGL_PLATFORM_DEVICE_EXT, devices[size_t(n)], "EGL device " + std::to_string(n)}};
    }
    std::vector<Candidate> list, software;
    for (size_t i = 0; i < devices.size(); ++i)
        (isSoftwareDevice(devices[i]) ? software : list)
            .push_back({EGL_PLATFORM_DEVICE_EXT, devices[i], "EGL device " + std::to_string(i)});
    if (hasExtension(ext, "EGL_MESA_platform_surfaceless"))
        list.push_back({EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, "EGL surfaceless"});
    list.insert(list.end(), software.begin(), software.end());
    return list;
}

// A current 3.3 core context on `display`, or the reason there is none
EGLContext createContext(EGLDisplay display, std::string& why) {
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) {
        why = "eglInitialize failed";
        return EGL_NO_CONTEXT;
    }
    const char* ext = eglQueryString(display, EGL_EXTENSIONS);
    if (!hasExtension(ext, "EGL_KHR_surfaceless_context") ||
        !hasExtension(ext, "EGL_KHR_create_context")) {
        why = "no EGL_KHR_surfaceless_context or EGL_KHR_create_context";
        return EGL_NO_CONTEXT;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        why = "eglBindAPI(EGL_OPENGL_API) failed";
        return EGL_NO_CONTEXT;
    }
    const EGLint configAttribs[] = {EGL_SURFACE_TYPE, 0, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                    EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    if (!eglChooseConfig(display, configAttribs, &config, 1, &configs) || configs < 1) {
        why = "no EGL config renders OpenGL";
        return EGL_NO_CONTEXT;
    }
    const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION_KHR,
                                     3,
                                     EGL_CONTEXT_MINOR_VERSION_KHR,
                                     3,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK_KHR,
                                     EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT_KHR,
                                     EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttribs);
    if (context == EGL_NO_CONTEXT) {
        why = "no OpenGL 3.3 core context";
        return EGL_NO_CONTEXT;
    }
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
        eglDestroyContext(display, context);
        why = "eglMakeCurrent failed";
        return EGL_NO_CONTEXT;
    }
    return context;
}

class EglContext final : public HeadlessContext {
  public:
    EglContext(int width, int height) {
        checkSize(width, height);
        const char* ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        auto getPlatformDisplay =
            eglFunction<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
        if (!hasExtension(ext, "EGL_EXT_platform_base") || !getPlatformDisplay)
            throw GlContextError("offscreen context (EGL): no eglGetPlatformDisplayEXT");
        std::string tried;
        for (const Candidate& c : candidates()) {
            EGLDisplay display = getPlatformDisplay(c.platform, c.native, nullptr);
            std::string why = "no display";
            if (display != EGL_NO_DISPLAY) {
                context_ = createContext(display, why);
                if (context_ != EGL_NO_CONTEXT) {
                    display_ = display;
                    source_ = c.name;
                    break;
                }
                eglTerminate(display);
            }
            tried += (tried.empty() ? "" : "; ") + c.name + ": " + why;
        }
        if (context_ == EGL_NO_CONTEXT)
            throw GlContextError("offscreen context (EGL): no OpenGL 3.3 core context (" +
                                 (tried.empty() ? std::string("no EGL platform") : tried) + ")");
        try {
            glGenFramebuffers(1, &fbo_);
            glGenRenderbuffers(1, &colour_);
            glGenRenderbuffers(1, &depth_);
            resize(width, height);
            info_ = verifyContext("offscreen context (" + source_ + ")");
            enableGlDebugOutput();
        } catch (...) {
            release(); // the destructor of a half-made object does not run
            throw;
        }
        if (const char* env = std::getenv("RAD_GL_INFO"); env && *env && *env != '0')
            std::fprintf(stderr, "OpenGL %s, %s (%s)\n", info_.version.c_str(),
                         info_.renderer.c_str(), source_.c_str());
    }
    ~EglContext() override { release(); }
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;

    void resize(int width, int height) override {
        checkSize(width, height);
        glBindRenderbuffer(GL_RENDERBUFFER, colour_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
        glBindRenderbuffer(GL_RENDERBUFFER, depth_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                  depth_);
        const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE)
            throw GlContextError("offscreen context (EGL): the " + std::to_string(width) + "x" +
                                 std::to_string(height) + " framebuffer is incomplete (status " +
                                 std::to_string(status) + ")");
        setDefaultFramebuffer(fbo_);
        width_ = width;
        height_ = height;
        glViewport(0, 0, width, height);
    }

    Image8 readPixels() const override {
        Image8 img(width_, height_);
        bindDefaultFramebuffer();
        glReadBuffer(GL_COLOR_ATTACHMENT0);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
        img.flipRows();
        return img;
    }

    int width() const override { return width_; }
    int height() const override { return height_; }
    const GlInfo& info() const override { return info_; }

  private:
    void release() {
        if (context_ == EGL_NO_CONTEXT) return;
        glDeleteFramebuffers(1, &fbo_);
        const GLuint rb[] = {colour_, depth_};
        glDeleteRenderbuffers(2, rb);
        setDefaultFramebuffer(0);
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
        eglTerminate(display_);
        context_ = EGL_NO_CONTEXT;
    }

    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
    std::string source_;                      // which EGL display drew, for messages
    GLuint fbo_ = 0, colour_ = 0, depth_ = 0; // the context's draw target: RGBA8 + depth/stencil
    int width_ = 0, height_ = 0;
    GlInfo info_;
};

} // namespace

std::unique_ptr<HeadlessContext> makeHeadlessContext(int width, int height) {
    return std::make_unique<EglContext>(width, height);
}

int maxHeadlessSize() {
    return eglMaxSize;
}

} // namespace rad
