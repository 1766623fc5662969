#include "shell/window/window_context.h"

#include "gl/debug_output.h"
#include "gl/gl.h"

#include <GL/freeglut.h>

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace rad {

namespace {

WindowOptions current;

void noDisplayAndExit() {
    std::fprintf(stderr,
                 "%s: no display to open a window on (DISPLAY %s); run %s --out FILE.png instead\n",
                 current.program.c_str(), std::getenv("DISPLAY") ? "unreachable" : "is not set",
                 current.offscreenTwin.c_str());
    std::exit(2);
}

// freeglut reports fatal errors through here, then exits: make that exit say what is wrong.
void glutError(const char* fmt, va_list ap) {
    char msg[512];
    std::vsnprintf(msg, sizeof msg, fmt, ap);
    if (std::strstr(msg, "display")) noDisplayAndExit();
    std::fprintf(stderr, "%s: freeglut: %s\n", current.program.c_str(), msg);
    std::exit(3);
}

} // namespace

int openWindow(int& argc, char** argv, const WindowOptions& options) {
    current = options;
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display) noDisplayAndExit();
    glutInitErrorFunc(glutError);
    glutInit(&argc, argv);
    glutInitContextVersion(3, 3);
    glutInitContextProfile(GLUT_CORE_PROFILE);
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(options.width, options.height);
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
    int id = glutCreateWindow(options.title.c_str());
    try {
        GlInfo info = verifyContext(options.program + " (freeglut window)");
        (void)info;
        enableGlDebugOutput();
    } catch (const GlContextError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        std::exit(3);
    }
    return id;
}

Image8 readWindowPixels(int width, int height) {
    Image8 img(width, height);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
    img.flipRows();
    return img;
}

} // namespace rad
