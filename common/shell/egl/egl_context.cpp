// The EGL provider of shell/common/headless.h: an OpenGL 3.3 core context with no window. The
// display comes from the device platform (a GPU, no X server) or Mesa's surfaceless platform
// (llvmpipe), chosen at run time; RAD_EGL_DEVICE=N picks the Nth EGL device. It draws into a
// pbuffer where the display has a pbuffer config and the size fits it (framebuffer 0 is then
// real, as with OSMesa, and llvmpipe rasterises exactly as OSMesa does), else into a
// framebuffer object of its own (gl/default_framebuffer.h).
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
                                 (devices.size() == 1 ? " EGL device" : " EGL devices") +
                                 ", numbered from 0)");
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

// A 3.3 core context on a display, current on `surface` (a 1x1 pbuffer) or on no surface
struct MadeContext {
    EGLContext context = EGL_NO_CONTEXT;
    EGLConfig pbufferConfig = nullptr; // null: the display has no RGBA8 + depth/stencil pbuffer
    EGLSurface surface = EGL_NO_SURFACE;
    int maxPbufferWidth = 0, maxPbufferHeight = 0;
};

// The display's RGBA8 + depth 24 + stencil 8 pbuffer config for OpenGL, or null
EGLConfig pbufferConfig(EGLDisplay display) {
    const EGLint attribs[] = {EGL_SURFACE_TYPE,
                              EGL_PBUFFER_BIT,
                              EGL_RENDERABLE_TYPE,
                              EGL_OPENGL_BIT,
                              EGL_RED_SIZE,
                              8,
                              EGL_GREEN_SIZE,
                              8,
                              EGL_BLUE_SIZE,
                              8,
                              EGL_ALPHA_SIZE,
                              8,
                              EGL_DEPTH_SIZE,
                              24,
                              EGL_STENCIL_SIZE,
                              8,
                              EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(display, attribs, &config, 1, &count) || count < 1) return nullptr;
    return config;
}

EGLSurface makePbuffer(EGLDisplay display, EGLConfig config, int width, int height) {
    const EGLint attribs[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
    return eglCreatePbufferSurface(display, config, attribs);
}

// A current 3.3 core context on an initialised `display`, or the reason there is none: on a
// pbuffer config where there is one, else surfaceless (it then draws into an FBO)
MadeContext createContext(EGLDisplay display, std::string& why) {
    MadeContext made;
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) {
        why = "eglInitialize failed";
        return made;
    }
    const char* ext = eglQueryString(display, EGL_EXTENSIONS);
    if (!hasExtension(ext, "EGL_KHR_create_context")) {
        why = "no EGL_KHR_create_context";
        return made;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        why = "eglBindAPI(EGL_OPENGL_API) failed";
        return made;
    }
    EGLConfig config = pbufferConfig(display);
    if (config) {
        made.pbufferConfig = config;
        eglGetConfigAttrib(display, config, EGL_MAX_PBUFFER_WIDTH, &made.maxPbufferWidth);
        eglGetConfigAttrib(display, config, EGL_MAX_PBUFFER_HEIGHT, &made.maxPbufferHeight);
    } else {
        if (!hasExtension(ext, "EGL_KHR_surfaceless_context")) {
            why = "no pbuffer config and no EGL_KHR_surfaceless_context";
            return made;
        }
        const EGLint anyConfig[] = {EGL_SURFACE_TYPE, 0, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                    EGL_NONE};
        EGLint configs = 0;
        if (!eglChooseConfig(display, anyConfig, &config, 1, &configs) || configs < 1) {
            why = "no EGL config renders OpenGL";
            return made;
        }
    }
    const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION_KHR,
                                     3,
                                     EGL_CONTEXT_MINOR_VERSION_KHR,
                                     3,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK_KHR,
                                     EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT_KHR,
                                     EGL_NONE};
    made.context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttribs);
    if (made.context == EGL_NO_CONTEXT) {
        why = "no OpenGL 3.3 core context";
        return made;
    }
    if (made.pbufferConfig) made.surface = makePbuffer(display, config, 1, 1);
    if ((made.pbufferConfig && made.surface == EGL_NO_SURFACE) ||
        !eglMakeCurrent(display, made.surface, made.surface, made.context)) {
        if (made.surface != EGL_NO_SURFACE) eglDestroySurface(display, made.surface);
        eglDestroyContext(display, made.context);
        why = made.pbufferConfig ? "no current context on a pbuffer" : "eglMakeCurrent failed";
        return MadeContext{};
    }
    return made;
}

// The display of one candidate, initialised, with a current context, or the reason why not
EGLDisplay openDisplay(const Candidate& c, MadeContext& made, std::string& why) {
    auto getPlatformDisplay =
        eglFunction<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
    EGLDisplay display = getPlatformDisplay(c.platform, c.native, nullptr);
    why = "no display";
    if (display == EGL_NO_DISPLAY) return EGL_NO_DISPLAY;
    made = createContext(display, why);
    if (made.context != EGL_NO_CONTEXT) return display;
    eglTerminate(display);
    return EGL_NO_DISPLAY;
}

void closeDisplay(EGLDisplay display, const MadeContext& made) {
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (made.surface != EGL_NO_SURFACE) eglDestroySurface(display, made.surface);
    eglDestroyContext(display, made.context);
    eglTerminate(display);
}

bool hasPlatformBase() {
    return hasExtension(eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS), "EGL_EXT_platform_base") &&
           eglFunction<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
}

class EglContext final : public HeadlessContext {
  public:
    EglContext(int width, int height) {
        checkSize(width, height);
        if (!hasPlatformBase())
            throw GlContextError("offscreen context (EGL): no eglGetPlatformDisplayEXT");
        std::string tried;
        for (const Candidate& c : candidates()) {
            std::string why;
            display_ = openDisplay(c, made_, why);
            if (display_ != EGL_NO_DISPLAY) {
                source_ = c.name;
                break;
            }
            tried += (tried.empty() ? "" : "; ") + c.name + ": " + why;
        }
        if (display_ == EGL_NO_DISPLAY)
            throw GlContextError("offscreen context (EGL): no OpenGL 3.3 core context (" +
                                 (tried.empty() ? std::string("no EGL platform") : tried) + ")");
        try {
            resize(width, height);
            info_ = verifyContext("offscreen context (" + source_ + ")");
            enableGlDebugOutput();
        } catch (...) {
            release(); // the destructor of a half-made object does not run
            throw;
        }
        if (const char* env = std::getenv("RAD_GL_INFO"); env && *env && *env != '0')
            std::fprintf(stderr, "OpenGL %s, %s (%s, %s)\n", info_.version.c_str(),
                         info_.renderer.c_str(), source_.c_str(),
                         fbo_ ? "framebuffer object" : "pbuffer");
    }
    ~EglContext() override { release(); }
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;

    // A pbuffer of the new size where it fits the display's pbuffers, else the FBO
    void resize(int width, int height) override {
        checkSize(width, height);
        if (made_.pbufferConfig && width <= made_.maxPbufferWidth &&
            height <= made_.maxPbufferHeight)
            resizePbuffer(width, height);
        else
            resizeFramebufferObject(width, height);
        width_ = width;
        height_ = height;
        glViewport(0, 0, width, height);
    }

    Image8 readPixels() const override {
        Image8 img(width_, height_);
        bindDefaultFramebuffer();
        if (fbo_) glReadBuffer(GL_COLOR_ATTACHMENT0); // a pbuffer reads its own buffer, as OSMesa
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
        img.flipRows();
        return img;
    }

    int width() const override { return width_; }
    int height() const override { return height_; }
    const GlInfo& info() const override { return info_; }

  private:
    void resizePbuffer(int width, int height) {
        const EGLSurface surface = makePbuffer(display_, made_.pbufferConfig, width, height);
        if (surface == EGL_NO_SURFACE)
            throw GlContextError("offscreen context (EGL): no " + std::to_string(width) + "x" +
                                 std::to_string(height) + " pbuffer (EGL error " +
                                 std::to_string(eglGetError()) + ")");
        if (!eglMakeCurrent(display_, surface, surface, made_.context)) {
            eglDestroySurface(display_, surface);
            throw GlContextError("offscreen context (EGL): the " + std::to_string(width) + "x" +
                                 std::to_string(height) + " pbuffer cannot be made current");
        }
        eglDestroySurface(display_, made_.surface);
        made_.surface = surface;
        deleteFramebufferObject();
        bindDefaultFramebuffer(); // 0, the pbuffer
    }

    void resizeFramebufferObject(int width, int height) {
        if (!fbo_) {
            glGenFramebuffers(1, &fbo_);
            glGenRenderbuffers(1, &colour_);
            glGenRenderbuffers(1, &depth_);
        }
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
    }

    void deleteFramebufferObject() {
        if (fbo_) {
            glDeleteFramebuffers(1, &fbo_); // unbinds it where it was bound
            const GLuint rb[] = {colour_, depth_};
            glDeleteRenderbuffers(2, rb);
            fbo_ = colour_ = depth_ = 0;
        }
        setDefaultFramebuffer(0);
    }

    void release() {
        if (display_ == EGL_NO_DISPLAY) return;
        deleteFramebufferObject();
        closeDisplay(display_, made_);
        display_ = EGL_NO_DISPLAY;
    }

    EGLDisplay display_ = EGL_NO_DISPLAY;
    MadeContext made_;   // the context, its pbuffer config and current pbuffer (if any)
    std::string source_; // which EGL display drew, for messages
    GLuint fbo_ = 0, colour_ = 0, depth_ = 0; // the FBO target (0: none): RGBA8 + depth/stencil
    int width_ = 0, height_ = 0;
    GlInfo info_;
};

// One line per EGL device: its number, the GL vendor and renderer of a context made on it
std::string describeDevices() {
    if (!hasPlatformBase()) return "EGL build: no EGL platform (no eglGetPlatformDisplayEXT)\n";
    const char* ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    const std::vector<EGLDeviceEXT> devices = hasExtension(ext, "EGL_EXT_platform_device")
                                                  ? queryDevices(ext)
                                                  : std::vector<EGLDeviceEXT>{};
    std::string text = "EGL build: " + std::to_string(devices.size()) +
                       (devices.size() == 1 ? " device" : " devices") +
                       " (RAD_EGL_DEVICE=N draws on device N)\n";
    for (size_t i = 0; i < devices.size(); ++i) {
        const Candidate c{EGL_PLATFORM_DEVICE_EXT, devices[i], ""};
        MadeContext made;
        std::string why;
        text += "  " + std::to_string(i) + ": ";
        const EGLDisplay display = openDisplay(c, made, why);
        if (display == EGL_NO_DISPLAY) {
            text += "no OpenGL 3.3 core context (" + why + ")";
        } else {
            const auto str = [](GLenum name) {
                const auto* p = reinterpret_cast<const char*>(glGetString(name));
                return std::string(p ? p : "?");
            };
            text += str(GL_VENDOR) + ", " + str(GL_RENDERER);
            closeDisplay(display, made);
        }
        text += isSoftwareDevice(devices[i]) ? " (software)\n" : "\n";
    }
    text += "Without RAD_EGL_DEVICE: the GPUs in this order, then Mesa's surfaceless platform";
    text += hasExtension(ext, "EGL_MESA_platform_surfaceless") ? "" : " (not offered here)";
    text += ", then the software devices.\n";
    return text;
}

} // namespace

std::unique_ptr<HeadlessContext> makeHeadlessContext(int width, int height) {
    return std::make_unique<EglContext>(width, height);
}

int maxHeadlessSize() {
    return eglMaxSize;
}

std::string headlessDevices() {
    return describeDevices();
}

} // namespace rad
