#include "shell/window/window_context.h"

#include "gl/debug_output.h"
#include "gl/gl.h"

#include <GL/freeglut.h>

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
    int id = glutCreateWindow(latin1Title(options.title).c_str());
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
