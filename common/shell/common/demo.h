// A course step as the shell runs it. A demo is a small class with a fixed set of callbacks
// (setup, reset, step, key, click, draw, overlay, keys, subject, panels); the shell owns
// everything else, the layout of every overlay included (shell/common/layout.h): the
// window or the offscreen context, the camera's mouse moves, the shared keys, the overlay with
// the step's title and the help, screenshots, the language, and `n`/`p` to the next or previous
// course step. The same demo file builds a freeglut program and an offscreen twin:
//
//   class MyStep : public rad::Demo { ... };
//   RAD_DEMO_MAIN(MyStep)
//
// Shared keys (reserved, a demo never sees them; declared once in shell.cpp, sharedKeyTable): h
// help, r reset, s screenshot, f full screen, n / p next / previous course step, l French /
// English, * text size, q quit, Esc stop the work under way (quit when nothing ran in the last
// two seconds). Space is the demo's own: step(), when its keys() declare <space>. Mouse: left
// drag orbits the camera about its target, right drag or the wheel zooms; a left click without a
// drag goes to Demo::click.
#pragma once

#include "core/display/camera.h"
#include "core/io/utf8.h"
#include "gl/painter.h"
#include "gl/text.h"
#include "shell/common/layout.h"

#include <algorithm>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rad {

enum class Language { fr, en };

// Keys as a demo receives them: a printable key is its character ('+', 'a'); the others are these.
// In an offscreen --keys string they are written <left>, <right>, <up>, <down>, <pgup>, <pgdn>,
// <esc>, <enter>, <space>.
namespace key {
inline constexpr int escape = 27, enter = 13;
inline constexpr int left = 0x101, right = 0x102, up = 0x103, down = 0x104, pageUp = 0x105,
                     pageDown = 0x106;
} // namespace key

// One line of the help (`h`): its keys, declared once in the --keys syntax, separated by spaces
// ("+ -", "<left> <right>", "o", "<space>", "<enter>"; "<click>" for a left click), and what they
// do in each language. The help shows the keys by their names in the language ("+ / -", "← →",
// "espace" / "space"); the shell hands a demo only the keys it declares (space goes to step()),
// and refuses to start a demo that declares one of the shell's own keys
// (shell/common/key_string.h: declaredKeyCodes, declaredKeyNames).
struct KeyHelp {
    std::string keys; // "+ -", "<left> <right>", "o", "<space>"
    std::string fr, en;
};

// The text a demo adds under its title: formulas, live values, notes. Sizes are the shell's.
class Overlay {
  public:
    enum class Style { formula, value, note };
    struct Line {
        std::string text;
        Style style;
    };
    // Valid UTF-8 whatever the text holds (an invalid byte shows as U+FFFD).
    void formula(const std::string& text) { lines.push_back({sanitizeUtf8(text), Style::formula}); }
    void value(const std::string& text) { lines.push_back({sanitizeUtf8(text), Style::value}); }
    void note(const std::string& text) { lines.push_back({sanitizeUtf8(text), Style::note}); }
    std::vector<Line> lines;
};

// What the shell offers a demo while it runs.
class App {
  public:
    virtual ~App() = default;

    int width() const { return width_; } // viewport, pixels
    int height() const { return height_; }
    // Overlay sizes are given for a 1080-pixel-high screen and multiplied by this (times the
    // text scale the viewer chose with `*`: 1, 1.25, 1.5625, 1.95, 2).
    double uiScale() const;
    double textScale() const { return textScale_; }
    // The smallest size of the shell's text on this screen, pixels: capitals 2.2 % of the height
    // (27.6 px at 768 pixels high, 38.8 at 1080), times the text scale of `*`. The text layer
    // never draws under it divided by that scale (TextRenderer::minimumSize: the demos' panels
    // keep the size of text ×1).
    double minTextSize() const;
    // Where the layout put a panel the demo asked for in Demo::panels: its rectangle (pixels)
    // and `scale`, what a size given for 1080p is multiplied by inside it (in place of uiScale).
    // A name not asked for, or a panel left out (no room even shrunk, text ×2 on a small screen:
    // PlacedPanel::shown() false): an empty rectangle at the origin, scale 0.
    PlacedPanel panel(const std::string& name) const;
    Language language() const { return language_; }
    // The French or the English text, by the current language. A copy: either may be a
    // temporary that ends with the caller's expression.
    std::string tr(std::string_view fr, std::string_view en) const {
        return std::string(language_ == Language::fr ? fr : en);
    }
    // A number with `digits` significant digits (fixed or scientific, whichever is shorter),
    // with a decimal comma in French.
    std::string number(double value, int digits = 4) const;
    // A count with its thousands grouped: "1 048 576" in French (narrow no-break spaces, U+202F),
    // "1,048,576" in English.
    std::string count(long long n) const;
    // A surface's or built-in scene's name as the overlay shows it: the built-in names in the
    // current language ("floor" -> "sol", "cathedral:6" -> "cathédrale:6"), others as they are.
    std::string surfaceName(const std::string& name) const;
    bool offscreen() const { return offscreen_; }

    // The camera: set it in reset(); the shell orbits and zooms it with the mouse.
    Camera& camera() { return camera_; }
    // The camera's matrix for the current viewport, with a depth range enclosing `scene`, and
    // the layout's framing (the image shifted and scaled to keep the subject clear of overlays).
    glm::dmat4 clipFromWorld(const Bounds& scene) const;

    // The line through pixel (x, y) of the view that clipFromWorld(scene) draws, from its point on
    // the near plane to its point on the far plane: what a click at that pixel points at (it
    // passes through the eye, the layout's framing included).
    struct PixelRay {
        point3 nearPoint, farPoint;
        vec3 direction() const { return glm::normalize(farPoint - nearPoint); }
    };
    PixelRay rayThrough(int x, int y, const Bounds& scene) const;

    Painter& painter() { return *painter_; }
    TextRenderer& text() { return *text_; }
    // Text at a world point (seen through the painter's last begin3D), centred on it; size in
    // 1080p pixels (scaled, and never under 1.3 times minTextSize), on a dark plate. With rise >
    // 0 the text stands that many 1080p pixels above the point instead (its baseline there),
    // clear of a marker drawn on it. Drawn when the shell flushes the text, after Demo::draw.
    void label(const point3& at, const std::string& text, const Rgba& colour, double size = 30,
               double rise = 0);
    // A line shown at the bottom for a few seconds (also printed on stdout), as valid UTF-8.
    void message(const std::string& text);
    // Keep drawing frames (an animation) instead of waiting for input.
    void animate(bool on) { animate_ = on; }
    // A progress line for long work done in slices between frames ("F: 120 / 400 rows"): shown
    // at the bottom, placed like any overlay, from the next frame until progress("") clears it;
    // frames keep coming while it shows. (Before setup() the shell already shows the step's
    // title and "computing…", so a long setup never leaves a black window.)
    void progress(const std::string& text) { progress_ = sanitizeUtf8(text); }
    const std::string& progressLine() const { return progress_; }
    // Work a key asks for that may take a second or more and cannot be sliced (a hemicube at a
    // fine resolution, a hierarchical solve): in a window the shell first draws one frame, the
    // picture as it is with `line` as the progress line, then runs `work` before the next frame,
    // so a long computation never starts behind an unchanged screen. Offscreen it runs at once.
    // A second request before the first has run replaces it (work reads the demo's state when
    // it runs, so the last key's setting is the one computed).
    void work(const std::string& line, std::function<void()> work);
    double now() const; // seconds since the program started

  protected:
    int width_ = 1, height_ = 1;
    Language language_ = Language::fr;
    bool offscreen_ = false, animate_ = false;
    Camera camera_;
    std::unique_ptr<Painter> painter_;
    std::unique_ptr<TextRenderer> text_;
    std::string message_, progress_;
    std::function<void()> pending_;  // App::work, waiting for its frame to be shown
    std::string progressBeforeWork_; // the progress line App::work replaced
    bool pendingShown_ = false;      // the frame announcing pending_ has been drawn
    struct Plate {
        double x, y, w, h;
        Rgba colour;
    };
    std::vector<Plate> plates_; // under this frame's labels (App::label), drawn before the text
    double messageUntil_ = 0;   // on the clock of now()
    Layout layout_;             // this frame's (shell/common/layout.h)
    double panelScale_ = 1;     // 1080p sizes of panels to pixels, before the layout shrinks one
    double textScale_ = 1;      // the `*` key: ×1.25 a press up to ×2, then back to 1
};

class Demo {
  public:
    virtual ~Demo() = default;
    virtual int courseStep() const = 0; // its number in shell/common/course.h
    virtual void setup(App&) {}         // once, the GL context current: build GPU resources
    virtual void reset(App&) {}         // after setup, and on `r`: the starting state
    virtual void step(App&) {}          // `space`: the demo's next stage
    virtual bool key(App&, int) { return false; }            // its own keys; true when used
    virtual bool click(App&, int, int) { return false; }     // a left click at a pixel
    virtual void draw(App& app) = 0;                         // the picture, cleared beforehand
    virtual void overlay(App&, Overlay&) {}                  // formulas and live values
    virtual std::vector<KeyHelp> keys() const { return {}; } // its own keys, for the help
    // Where the step lives in the library, for the help's last line and --help: the file from
    // the repository's root and the function, "common/core/formfactors/lambert.h —
    // pointToPolygon()" (empty: no line).
    virtual std::string code() const { return {}; }
    // The step's subject, the world box of what it is about: the shell projects it through the
    // camera each frame, places every overlay off it and frames the view to leave it room. An
    // empty box (the default): no subject.
    virtual Bounds subject(const App&) const { return {}; }
    // The demo's own overlays (plot, legend, inset), each named with its size in 1080p pixels;
    // the shell places them (App::panel) before draw(). The demo never places a panel itself.
    virtual void panels(App&, std::vector<PanelRequest>&) {}
    // Esc while long work runs in slices between frames: stop it (keeping what is done) and
    // return true; Esc quits only when this returns false.
    virtual bool cancel(App&) { return false; }
    // The step's key numbers at full precision, each named ("sum", "residual"): what the overlay
    // shows rounded, for the tests that hold two builds to the same answer (the offscreen twin's
    // --values FILE, the web page's state).
    virtual void values(const App&, std::vector<std::pair<std::string, double>>&) const {}
    // A scene file the user gives the running step (the web page's drop zone and file picker):
    // true when this step takes scenes and has opened it; throws InputError for a bad file, the
    // step unchanged.
    virtual bool open(App&, const std::string&) { return false; }
};

// A bounded setting changed by a key (+ / - doubling a resolution, a step of a height): `value`
// becomes `wanted` brought into [lo, hi]. True when that changed it: the demo recomputes only
// then, so a key pressed at a bound costs nothing (2000 '+' at the largest resolution are free).
template <class T> bool setBounded(T& value, const T& wanted, const T& lo, const T& hi) {
    const T next = std::clamp(wanted, lo, hi);
    if (next == value) return false;
    value = next;
    return true;
}

using DemoFactory = std::unique_ptr<Demo> (*)();

// The program's main: in a window (freeglut) or offscreen (OSMesa), by the shell linked. (The
// web build has one main for every step, shell/web/run_web.cpp.)
int runDemo(int argc, char** argv, DemoFactory make);

} // namespace rad

#if defined(RAD_SHELL_WEB)
namespace rad {
// The web build links every step into one module (shell/web/): each demo file registers its
// factory under its program name, the file's name without folder and extension, and the page
// says which step starts; n / p then switch steps inside the page, in one WebGL context.
bool registerDemo(const char* sourceFile, DemoFactory make);
} // namespace rad
#define RAD_DEMO_MAIN(DemoClass)                                                                   \
    static const bool radDemoRegistered = rad::registerDemo(                                       \
        __FILE__, []() -> std::unique_ptr<rad::Demo> { return std::make_unique<DemoClass>(); });
#else
#define RAD_DEMO_MAIN(DemoClass)                                                                   \
    int main(int argc, char** argv) {                                                              \
        return rad::runDemo(argc, argv, []() -> std::unique_ptr<rad::Demo> {                       \
            return std::make_unique<DemoClass>();                                                  \
        });                                                                                        \
    }
#endif
