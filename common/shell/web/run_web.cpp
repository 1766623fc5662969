// The web runner: the course in a browser page (emscripten, WebGL2 = OpenGL ES 3.0). One module
// holds every step (each demo file registers itself, shell/common/demo.h); the page names the
// step to start in the module's arguments (its program name, then --lang, --keys as on the
// desktop, and --still for the tests: the offscreen twin's behaviour, see WebRunner::still). The
// browser owns the loop: each animation frame draws when something changed or the demo animates, so
// long work sliced between frames (App::progress) runs exactly as in the window. n / p switch steps
// inside the page: the next step's "computing…" frame replaces the last frame of this one in the
// same callback, so the canvas never shows a blank between them.
//
// What the page's script may call (web/course.js): rad_web_state() (a JSON snapshot for the
// browser tests), rad_web_open(path) (a scene file written into the module's file system, for
// step 11's drop zone and file picker).
#include "core/base/error.h"
#include "core/io/image.h"
#include "gl/context_check.h"
#include "shell/common/options.h"
#include "shell/common/shell.h"

#include <emscripten.h>
#include <emscripten/html5.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

// EM_ASM's JavaScript names its arguments $0, $1...
#pragma clang diagnostic ignored "-Wdollar-in-identifier-extension"

namespace rad {

namespace {

std::map<std::string, DemoFactory>& registry() {
    static std::map<std::string, DemoFactory> demos;
    return demos;
}

// Everything the page's one loop needs, in one place.
struct WebRunner {
    std::unique_ptr<Shell> shell;
    ShellOptions options;
    std::string error; // the last refusal shown on the page (bad keys, a bad scene file)
    bool started = false, waitingShown = false, dirty = true;
    // ?still (--still): the page behaves as the offscreen twin, for the browser tests that
    // compare the two: the demo's work done before its frame instead of sliced, no animation
    bool still = false;
    long frames = 0;
    double setupSeconds = 0; // the step's setup and the page's keys, for the timing table
    int width = 1, height = 1;
    int screenshots = 0;
    // Two fingers on the canvas: the distance between them at the last zoom step
    double pinch = 0;
} web;

// The page shows a refusal in its own line (and the console): never only in the console.
void showError(const std::string& text) {
    web.error = text;
    std::fprintf(stderr, "%s\n", text.c_str());
    EM_ASM({ radShowError(UTF8ToString($0)); }, text.c_str());
}

// The canvas' drawing-buffer size follows its size on the page times the device's pixel ratio.
void fitCanvas() {
    double cssW = 1, cssH = 1;
    emscripten_get_element_css_size("#canvas", &cssW, &cssH);
    const double ratio = std::min(emscripten_get_device_pixel_ratio(), 2.0);
    const int w = std::max(1, int(std::lround(cssW * ratio)));
    const int h = std::max(1, int(std::lround(cssH * ratio)));
    if (w == web.width && h == web.height) return;
    emscripten_set_canvas_element_size("#canvas", w, h);
    web.width = w, web.height = h;
    if (web.shell) web.shell->resize(w, h);
    web.dirty = true;
}

void startStep(const std::string& program, Language language) {
    const auto found = registry().find(program);
    if (found == registry().end()) {
        showError("no course step named '" + program + "' in this module");
        return;
    }
    web.shell.reset(); // the last step's GL objects go first
    web.shell = std::make_unique<Shell>(found->second(), program, language, web.still);
    web.started = false;
    web.shell->prepare(web.width, web.height);
    // Drawn now, in this callback: the canvas goes from the last frame straight to this one
    web.shell->renderWaiting();
    web.waitingShown = true;
    const CourseStep* step = web.shell->courseStep();
    const std::string title =
        step ? std::to_string(step->number) + ". " + web.shell->tr(step->titleFr, step->titleEn)
             : program;
    EM_ASM({ radStepShown(UTF8ToString($0), UTF8ToString($1)); }, program.c_str(), title.c_str());
}

void switchStep(int delta) {
    const CourseStep* next =
        nextCourseStep(web.shell->courseStep(), delta,
                       [](const std::string& p) { return registry().count(p) > 0; });
    if (next) {
        startStep(next->program, web.shell->language());
        return;
    }
    web.shell->message(web.shell->tr(
        delta > 0 ? "C’est la dernière étape construite." : "C’est la première étape.",
        delta > 0 ? "This is the last step built." : "This is the first step."));
}

// A frame drawn and read back at once (the drawing buffer lasts only until the browser shows
// it), as PNG bytes. `capture`: without the transient message, as a screenshot.
std::string framePng(bool capture) {
    web.shell->render(capture);
    Image8 img(web.width, web.height);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, web.width, web.height, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
    img.flipRows();
    for (size_t k = 3; k < img.rgba.size(); k += 4) img.rgba[k] = 255; // opaque, as the desktop's
    return pngBytes(img);
}

void screenshot() {
    const std::string name =
        web.shell->program() + "-" + std::to_string(++web.screenshots) + ".png";
    const std::string png = framePng(true);
    EM_ASM({ radDownload(UTF8ToString($0), HEAPU8.subarray($1, $1 + $2)); }, name.c_str(),
           png.data(), png.size());
    web.shell->message(web.shell->tr("Capture téléchargée : ", "Screenshot downloaded: ") + name);
}

void act(ShellAction a) {
    switch (a) {
    case ShellAction::none:
        break;
    case ShellAction::quit: // a page does not close itself: back to the course's table
        EM_ASM({ radQuit(); });
        break;
    case ShellAction::fullScreen:
        EM_ASM({ radToggleFullScreen(); });
        break;
    case ShellAction::screenshot:
        screenshot();
        break;
    case ShellAction::nextStep:
        switchStep(+1);
        break;
    case ShellAction::previousStep:
        switchStep(-1);
        break;
    }
    web.dirty = true;
}

// The key as the shell takes it: a printable character, or one of key:: (demo.h); 0 for the
// keys the page leaves to the browser (with Ctrl, Alt or Meta, function keys, Tab).
int shellKey(const EmscriptenKeyboardEvent& e) {
    if (e.ctrlKey || e.altKey || e.metaKey) return 0;
    const std::string k = e.key;
    if (k == "Escape") return key::escape;
    if (k == "ArrowLeft") return key::left;
    if (k == "ArrowRight") return key::right;
    if (k == "ArrowUp") return key::up;
    if (k == "ArrowDown") return key::down;
    if (k == "PageUp") return key::pageUp;
    if (k == "PageDown") return key::pageDown;
    if (k.size() == 1 && k[0] >= ' ' && k[0] < 127) return k[0];
    return 0;
}

EM_BOOL onKey(int, const EmscriptenKeyboardEvent* e, void*) {
    const int k = shellKey(*e);
    if (k == 0 || !web.shell) return EM_FALSE;
    if (web.started) act(web.shell->key(k));
    return EM_TRUE; // taken: no page scroll on space or the arrows
}

// Mouse and touch positions in drawing-buffer pixels.
void toPixels(double cssX, double cssY, int& x, int& y) {
    double cssW = 1, cssH = 1;
    emscripten_get_element_css_size("#canvas", &cssW, &cssH);
    x = int(std::lround(cssX * web.width / std::max(cssW, 1.0)));
    y = int(std::lround(cssY * web.height / std::max(cssH, 1.0)));
}

EM_BOOL onMouse(int type, const EmscriptenMouseEvent* e, void*) {
    if (!web.shell || !web.started) return EM_FALSE;
    int x = 0, y = 0;
    toPixels(e->targetX, e->targetY, x, y);
    const int button = e->button == 0 ? 0 : e->button == 2 ? 2 : 1;
    if (type == EMSCRIPTEN_EVENT_MOUSEDOWN) web.shell->mouseDown(button, x, y);
    if (type == EMSCRIPTEN_EVENT_MOUSEUP) web.shell->mouseUp(button, x, y);
    if (type == EMSCRIPTEN_EVENT_MOUSEMOVE) web.shell->mouseMove(x, y);
    web.dirty = true;
    return EM_TRUE;
}

EM_BOOL onWheel(int, const EmscriptenWheelEvent* e, void*) {
    if (!web.shell || !web.started || e->deltaY == 0) return EM_FALSE;
    web.shell->wheel(e->deltaY < 0 ? 1 : -1);
    web.dirty = true;
    return EM_TRUE;
}

// One finger: the left button (a drag orbits, a tap clicks). Two: a pinch zooms, a wheel
// click for every 10 % the fingers' distance changes.
EM_BOOL onTouch(int type, const EmscriptenTouchEvent* e, void*) {
    if (!web.shell || !web.started) return EM_FALSE;
    int x = 0, y = 0;
    if (e->numTouches >= 2) {
        const double d = std::hypot(double(e->touches[0].targetX - e->touches[1].targetX),
                                    double(e->touches[0].targetY - e->touches[1].targetY));
        if (type == EMSCRIPTEN_EVENT_TOUCHSTART || web.pinch <= 0) {
            web.shell->mouseUp(1, 0, 0); // a second finger ends the first one's drag
            web.pinch = d;
        } else if (d > 1.1 * web.pinch || d < web.pinch / 1.1) {
            web.shell->wheel(d > web.pinch ? 1 : -1);
            web.pinch = d;
        }
    } else if (e->numTouches == 1) {
        toPixels(e->touches[0].targetX, e->touches[0].targetY, x, y);
        if (type == EMSCRIPTEN_EVENT_TOUCHSTART) web.shell->mouseDown(0, x, y), web.pinch = 0;
        if (type == EMSCRIPTEN_EVENT_TOUCHMOVE) web.shell->mouseMove(x, y);
        if (type == EMSCRIPTEN_EVENT_TOUCHEND || type == EMSCRIPTEN_EVENT_TOUCHCANCEL)
            web.shell->mouseUp(0, x, y), web.pinch = 0;
    }
    web.dirty = true;
    return EM_TRUE;
}

EM_BOOL onResize(int, const EmscriptenUiEvent*, void*) {
    fitCanvas();
    return EM_FALSE;
}

// The first frames of a step: "computing…" is on the canvas; the next frame does the setup
// (which may take seconds), replays the page's keys, then draws the step.
void startDemo() {
    const double t0 = web.shell->now();
    try {
        web.shell->start(web.width, web.height);
        web.started = true;
        const std::string keys = web.options.keys;
        web.options.keys.clear(); // the page's keys are for the step it opened, once
        for (ShellAction a : web.shell->replay(keys))
            if (a != ShellAction::quit) act(a);
        web.setupSeconds = web.shell->now() - t0;
    } catch (const InputError& e) {
        web.started = true;
        showError(web.shell->program() + ": " + e.what());
    } catch (const GlContextError& e) {
        showError(web.shell->program() + ": " + e.what());
        web.shell.reset();
    }
}

void frame() {
    if (!web.shell) return;
    fitCanvas();
    if (!web.started) {
        if (!web.waitingShown) {
            web.shell->renderWaiting();
            web.waitingShown = true;
            return;
        }
        startDemo();
        if (!web.shell) return;
        web.dirty = true;
    }
    if (!web.dirty && !web.shell->animating()) return; // the canvas keeps the last frame
    web.dirty = false;
    try {
        web.shell->render();
        ++web.frames;
    } catch (const InputError& e) {
        showError(web.shell->program() + ": " + e.what());
    } catch (const GlContextError& e) {
        showError(web.shell->program() + ": " + e.what());
        web.shell.reset();
    }
}

bool makeContext() {
    EmscriptenWebGLContextAttributes a;
    emscripten_webgl_init_context_attributes(&a);
    a.majorVersion = 2; // WebGL2 = OpenGL ES 3.0
    a.minorVersion = 0;
    a.alpha = EM_FALSE;
    a.depth = EM_TRUE;
    a.stencil = EM_TRUE;
    a.antialias = EM_FALSE; // the desktop contexts are single-sampled too
    a.preserveDrawingBuffer = EM_FALSE;
    a.enableExtensionsByDefault = EM_TRUE; // EXT_color_buffer_float for the float targets
    const EMSCRIPTEN_WEBGL_CONTEXT_HANDLE ctx = emscripten_webgl_create_context("#canvas", &a);
    if (ctx <= 0) return false;
    emscripten_webgl_make_context_current(ctx);
    emscripten_webgl_enable_extension(ctx, "EXT_color_buffer_float");
    return true;
}

} // namespace

bool registerDemo(const char* sourceFile, DemoFactory make) {
    std::string name = sourceFile;
    name = name.substr(name.find_last_of('/') + 1);
    name = name.substr(0, name.find('.'));
    registry()[name] = make;
    return true;
}

int runWeb(int argc, char** argv) {
    const std::string program = programName(argc > 0 ? argv[0] : nullptr);
    try {
        // --still is the page's alone; the rest are the window's options
        std::vector<char*> args;
        for (int i = 0; i < argc; ++i)
            if (std::string(argv[i]) == "--still")
                web.still = true;
            else
                args.push_back(argv[i]);
        web.options = parseShellOptions(int(args.size()), args.data(), false);
    } catch (const InputError& e) {
        showError(program + ": " + e.what());
        return 2;
    }
    if (!makeContext()) {
        showError(program + ": this browser gives no WebGL2 context (OpenGL ES 3.0), which the "
                            "course needs");
        return 3;
    }
    fitCanvas();
    try {
        verifyContext("web page");
    } catch (const GlContextError& e) {
        showError(program + ": " + e.what());
        return 3;
    }
    emscripten_set_keydown_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, EM_FALSE, onKey);
    emscripten_set_mousedown_callback("#canvas", nullptr, EM_FALSE, onMouse);
    emscripten_set_mouseup_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, EM_FALSE, onMouse);
    emscripten_set_mousemove_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, EM_FALSE, onMouse);
    emscripten_set_wheel_callback("#canvas", nullptr, EM_FALSE, onWheel);
    emscripten_set_touchstart_callback("#canvas", nullptr, EM_FALSE, onTouch);
    emscripten_set_touchmove_callback("#canvas", nullptr, EM_FALSE, onTouch);
    emscripten_set_touchend_callback("#canvas", nullptr, EM_FALSE, onTouch);
    emscripten_set_touchcancel_callback("#canvas", nullptr, EM_FALSE, onTouch);
    emscripten_set_resize_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, EM_FALSE, onResize);
    try {
        startStep(program, web.options.language);
    } catch (const GlContextError& e) {
        showError(program + ": " + e.what());
        return 3;
    }
    emscripten_set_main_loop(frame, 0, false);
    return 0;
}

} // namespace rad

extern "C" {

// A snapshot for the browser tests: the step, whether its first frame is drawn, whether work is
// still going on, the last frame's layout (shell.h's report: the help panel shows there) and
// the step's own numbers at full precision (Demo::values).
EMSCRIPTEN_KEEPALIVE const char* rad_web_state() {
    using rad::web;
    static std::string text;
    nlohmann::json j;
    j["error"] = web.error;
    j["frames"] = web.frames;
    j["setup_s"] = web.setupSeconds;
    j["started"] = web.started;
    if (web.shell) {
        const rad::CourseStep* step = web.shell->courseStep();
        j["program"] = web.shell->program();
        j["step"] = step ? step->number : 0;
        j["language"] = web.shell->language() == rad::Language::fr ? "fr" : "en";
        j["busy"] = !web.started || web.shell->animating() || web.dirty;
        j["progress"] = web.shell->progressLine();
        j["help"] = web.shell->helpShown();
        j["layout"] = web.started ? web.shell->layoutReport() : "";
        nlohmann::json values = nlohmann::json::object();
        if (web.started)
            for (const auto& [name, value] : web.shell->values()) values[name] = value;
        j["values"] = values;
    }
    text = j.dump();
    return text.c_str();
}

// The current frame drawn again and read back, as a PNG file in the module's file system (for
// the browser tests, which compare it with the native twin's image of the same state): its
// path, or "" before the step's first frame.
EMSCRIPTEN_KEEPALIVE const char* rad_web_capture() {
    using rad::web;
    static const std::string path = "/capture.png";
    if (!web.shell || !web.started) return "";
    const std::string png = rad::framePng(false);
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return "";
    std::fwrite(png.data(), 1, png.size(), f);
    std::fclose(f);
    return path.c_str();
}

// A scene file the page wrote into the module's file system: given to the step (step 11 opens
// it through the suite's OBJ loader). 1 taken, 0 refused (the message is on the page).
EMSCRIPTEN_KEEPALIVE int rad_web_open(const char* path) {
    using rad::web;
    if (!web.shell || !web.started) return 0;
    try {
        web.error.clear();
        const bool taken = web.shell->open(path);
        if (!taken)
            rad::showError(web.shell->tr("Cette étape n’ouvre pas de fichier de scène.",
                                         "This step opens no scene file."));
        web.dirty = true;
        return taken ? 1 : 0;
    } catch (const rad::InputError& e) {
        rad::showError(e.what());
        web.dirty = true;
        return 0;
    }
}

} // extern "C"

int main(int argc, char** argv) {
    return rad::runWeb(argc, argv);
}
