#include "shell/window/window_context.h"

#include "gl/debug_output.h"
#include "gl/gl.h"

#include <GL/freeglut.h>
#include <GL/glx.h>
#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <dlfcn.h>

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
    (void)fullscreen; // asked for before the window was mapped (XMapWindow below)
    XFlush(display);
}

// Whether the window manager switches full screen through _NET_WM_STATE (EWMH): without one
// (or with an older one) freeglut's own glutFullScreen, a window the screen's size, is used.
bool ewmhFullScreen(Display* display) {
    const Atom supported = XInternAtom(display, "_NET_SUPPORTED", True);
    const Atom wanted = XInternAtom(display, "_NET_WM_STATE_FULLSCREEN", True);
    if (supported == None || wanted == None) return false;
    Atom type = None;
    int format = 0;
    unsigned long count = 0, after = 0;
    unsigned char* data = nullptr;
    const Window root = DefaultRootWindow(display);
    if (XGetWindowProperty(display, root, supported, 0, 4096, False, XA_ATOM, &type, &format,
                           &count, &after, &data) != Success ||
        !data)
        return false;
    const Atom* atoms = reinterpret_cast<const Atom*>(data);
    const bool found = std::find(atoms, atoms + count, wanted) != atoms + count;
    XFree(data);
    return found;
}

// The window as it is mapped. freeglut maps the window inside glutCreateWindow and waits there
// until it is on screen, and its window has no background (whatever the screen held, black
// under Xvfb): so the window manager first showed a decorated, black window of the screen's
// size and only then, on glutFullScreen, went full screen (about 0.4 s). Before that one map,
// the window is given the shell's background colour (the colour of its first frame, with
// "computing…") and, when it opens full screen, the state _NET_WM_STATE_FULLSCREEN, which the
// window manager reads as it maps it: the first thing seen is then the full-screen window.
// Started by the previous step's hand-over (keepScreen), the window keeps no background at all:
// until its first frame it shows what the screen held, that step's last frame.
bool beforeMap = false; // openWindow is between glutCreateWindow's start and its end
void prepareMap(Display* display, Window window) {
    XWindowAttributes a;
    if (current.keepScreen) {
        XSetWindowBackgroundPixmap(display, window, None); // the screen's pixels stay
    } else if (XGetWindowAttributes(display, window, &a) && a.visual && a.visual->red_mask) {
        const auto channel = [](double v, unsigned long mask) {
            const int shift = __builtin_ctzl(mask);
            return static_cast<unsigned long>(v * double(mask >> shift) + 0.5) << shift;
        };
        XSetWindowBackground(display, window,
                             channel(0.085, a.visual->red_mask) |
                                 channel(0.095, a.visual->green_mask) |
                                 channel(0.115, a.visual->blue_mask));
    }
    if (current.fullscreen) {
        Atom state = XInternAtom(display, "_NET_WM_STATE_FULLSCREEN", False);
        XChangeProperty(display, window, XInternAtom(display, "_NET_WM_STATE", False), XA_ATOM, 32,
                        PropModeReplace, reinterpret_cast<const unsigned char*>(&state), 1);
    }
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
        if (options.x >= 0 && options.y >= 0) glutInitWindowPosition(options.x, options.y);
    }
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
    beforeMap = true;
    int id = glutCreateWindow(latin1Title(options.title).c_str());
    beforeMap = false;
    setWindowNames(options.title, options.program, options.fullscreen);
    // Already full screen where the window manager read the state at the map; else freeglut's.
    if (options.fullscreen && !ewmhFullScreen(glXGetCurrentDisplay())) glutFullScreen();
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

void setFullScreen(bool on) {
    Display* display = glXGetCurrentDisplay();
    const GLXDrawable window = glXGetCurrentDrawable();
    if (!display || !window || !ewmhFullScreen(display)) {
        on ? glutFullScreen() : glutLeaveFullScreen();
        return;
    }
    // The window manager's own switch (EWMH): 1 adds the state, 0 removes it. freeglut's
    // glutFullScreen would toggle it instead, and freeglut does not know the window opened full
    // screen.
    XEvent e{};
    e.xclient.type = ClientMessage;
    e.xclient.window = window;
    e.xclient.message_type = XInternAtom(display, "_NET_WM_STATE", False);
    e.xclient.format = 32;
    e.xclient.data.l[0] = on ? 1 : 0;
    e.xclient.data.l[1] = long(XInternAtom(display, "_NET_WM_STATE_FULLSCREEN", False));
    e.xclient.data.l[3] = 1; // from an application
    XSendEvent(display, DefaultRootWindow(display), False,
               SubstructureRedirectMask | SubstructureNotifyMask, &e);
    XFlush(display);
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

// Interposes Xlib's XMapWindow for freeglut, which calls it once in glutCreateWindow (see
// prepareMap): the program's definition is found before libX11's; the real one is then called.
extern "C" int XMapWindow(Display* display, Window window) {
    using Map = int (*)(Display*, Window);
    static const Map real = reinterpret_cast<Map>(dlsym(RTLD_NEXT, "XMapWindow"));
    if (rad::beforeMap) rad::prepareMap(display, window);
    return real ? real(display, window) : 0;
}
