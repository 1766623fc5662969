#include "gl/context_check.h"

#include "gl/gl.h"

#include <cstdio>
#include <cstdlib>

namespace rad {

namespace {
std::string str(GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? reinterpret_cast<const char*>(s) : "";
}
} // namespace

GlInfo verifyContext(const std::string& shell) {
    GlInfo info{str(GL_VERSION), str(GL_RENDERER), str(GL_VENDOR)};
    if (info.version.empty() || info.renderer.empty())
        throw GlContextError(shell +
                             ": the OpenGL context answers no GL_VERSION/GL_RENDERER: it would "
                             "draw nothing (is another GL provider linked into this program?)");
    int major = 0, minor = 0;
#if RAD_GLES
    // "OpenGL ES 3.0 (WebGL 2.0 ...)": ES 3.0 is what WebGL2 gives, the desktop's 3.3 core less
    // what gl/gl.h lists
    std::sscanf(info.version.c_str(), "OpenGL ES %d.%d", &major, &minor);
    const int needed = 30;
#else
    std::sscanf(info.version.c_str(), "%d.%d", &major, &minor);
    const int needed = 33;
#endif
    if (major * 10 + minor < needed)
        throw GlContextError(shell + ": OpenGL " + info.version + " is older than the " +
                             std::to_string(needed / 10) + "." + std::to_string(needed % 10) +
                             " this suite needs");
    // A clear colour must read back: the cheapest proof that this context reaches its pixels.
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    unsigned char px[4] = {0, 0, 0, 0};
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    auto near = [](int a, int b) { return std::abs(a - b) <= 2; };
    if (!near(px[0], 64) || !near(px[1], 128) || !near(px[2], 191))
        throw GlContextError(shell + ": a cleared pixel reads back as (" + std::to_string(px[0]) +
                             ", " + std::to_string(px[1]) + ", " + std::to_string(px[2]) +
                             ") instead of (64, 128, 191): this context does not draw");
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    checkGlError("context check");
    return info;
}

void checkGlError(const char* where) {
    std::string errors;
    for (int guard = 0; guard < 16; ++guard) {
        GLenum e = glGetError();
        if (e == GL_NO_ERROR) break;
        char buf[32];
        std::snprintf(buf, sizeof buf, "%s0x%04x", errors.empty() ? "" : ", ", e);
        errors += buf;
    }
    if (!errors.empty())
        throw GlContextError(std::string("OpenGL error at ") + where + ": " + errors);
}

} // namespace rad
