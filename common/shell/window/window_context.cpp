#include "shell/window/window_context.h"

#include "gl/debug_output.h"
#include "gl/gl.h"

#include <GL/freeglut.h>
#include <GL/glx.h>
#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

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

// freeglut hands the title to X as a Latin-1 string (WM_NAME), so UTF-8 bytes would show as
// "scÃ¨nes": decode the UTF-8 title, keep what Latin-1 has (the French accents), write dashes and
// quotes as their ASCII forms and anything else as '?'.
std::string latin1Title(const std::string& utf8) {
    std::string out;
    for (size_t i = 0; i < utf8.size();) {
        const unsigned char c = static_cast<unsigned char>(utf8[i]);
        const int length = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : 4;
        char32_t cp = length == 1 ? c : c & (0x3F >> (length - 1));
        for (int k = 1; k < length && i + size_t(k) < utf8.size(); ++k)
            cp = (cp << 6) | (static_cast<unsigned char>(utf8[i + size_t(k)]) & 0x3F);
        i += size_t(length);
        if (cp == U'\u2014' || cp == U'\u2013')
            out += '-';
        else if (cp == U'\u2019' || cp == U'\u2018')
            out += '\'';
        else
            out += cp <= 0xFF ? char(cp) : '?';
    }
    return out;
}

// freeglut writes the title as WM_NAME only, which X reads as Latin-1: the window manager's
// UTF-8 name (_NET_WM_NAME, _NET_WM_ICON_NAME) is set here through Xlib on the window freeglut
// made current, with WM_CLASS (the program, "Radiosity") so that a window manager can group and
// place the course's windows; full screen is asked for at once. Nothing happens where the context
// is not GLX's.
void setWindowNames(const std::string& utf8Title, const std::string& program, bool fullscreen) {
    Display* display = glXGetCurrentDisplay();
    const GLXDrawable window = glXGetCurrentDrawable();
    if (!display || !window) return;
    const Atom utf8 = XInternAtom(display, "UTF8_STRING", False);
    const auto* bytes = reinterpret_cast<const unsigned char*>(utf8Title.data());
    for (const char* property : {"_NET_WM_NAME", "_NET_WM_ICON_NAME"})
        XChangeProperty(display, window, XInternAtom(display, property, False), utf8, 8,
                        PropModeReplace, bytes, int(utf8Title.size()));
    std::string name = program, className = "Radiosity";
    XClassHint hint;
    hint.res_name = name.data();
    hint.res_class = className.data();
    XSetClassHint(display, window, &hint);
    if (fullscreen) { // the state as early as can be (freeglut maps the window as it makes it)
        Atom state = XInternAtom(display, "_NET_WM_STATE_FULLSCREEN", False);
        XChangeProperty(display, window, XInternAtom(display, "_NET_WM_STATE", False), XA_ATOM, 32,
                        PropModeReplace, reinterpret_cast<const unsigned char*>(&state), 1);
    }
    XFlush(display);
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
    if (options.fullscreen) { // the screen's size from the start: no decorated frame first
        glutInitWindowPosition(0, 0);
        glutInitWindowSize(screenWidth(), screenHeight());
    } else {
        glutInitWindowSize(std::min(options.width, screenWidth()),
                           std::min(options.height, screenHeight()));
    }
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
    int id = glutCreateWindow(latin1Title(options.title).c_str());
    setWindowNames(options.title, options.program, options.fullscreen);
    if (options.fullscreen) glutFullScreen();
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

int screenWidth() {
    const int w = glutGet(GLUT_SCREEN_WIDTH);
    return w > 0 ? w : 1920;
}

int screenHeight() {
    const int h = glutGet(GLUT_SCREEN_HEIGHT);
    return h > 0 ? h : 1080;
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
