// The part of the shell that both runners share: it owns the demo, turns keys and mouse moves
// into the demo's callbacks or the shared actions, draws a frame (demo, then the overlay), and
// replays an offscreen --keys string through the very same key handler.
#pragma once

#include "shell/common/course.h"
#include "shell/common/demo.h"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace rad {

// What a key asks of the runner (the rest the shell does itself).
enum class ShellAction { none, quit, fullScreen, screenshot, nextStep, previousStep };

class Shell : public App {
  public:
    // `program`: this program's name without "-offscreen" (for screenshots and n / p).
    Shell(std::unique_ptr<Demo> demo, std::string program, Language language, bool offscreen);
    ~Shell() override;

    // With the GL context current and the viewport's size: builds the painter, the text, the demo.
    void start(int width, int height);
    // The painter and the text only, for renderWaiting() before the demo's setup.
    void prepare(int width, int height);
    // A frame before the demo's setup: the step's title and "computing…".
    void renderWaiting();
    void resize(int width, int height);
    // Draws one frame into the bound framebuffer (cleared first). `capture`: a frame for a
    // screenshot, without the transient message.
    void render(bool capture = false);

    // What the last frame laid out: the subject's region and every overlay's rectangle, and the
    // smallest text size it drew (pixels); for the layout test (offscreen --layout FILE).
    const Layout& laidOut() const { return layout_; }
    double smallestTextDrawn() const { return smallestText_; }
    // The last frame's layout as text: "size W H", "subject X Y W H" (or "subject none"), one
    // "overlay NAME X Y W H" per overlay, "text-min PX", a "line TEXT" per line of text shown,
    // a "framing-changes N" (the frames so far whose subject moved from the frame before), and a
    // "progress-seen TEXT" per progress line drawn in any frame so far (in order).
    std::string layoutReport() const;
    // "glyphs-missing" and then, as U+XXXX, each code point the overlay font has no glyph for,
    // in the last frame's text and in the step's declarations in both languages (its title, its
    // keys and the shared ones, the hint line, the demo's overlay lines); for the layout test.
    std::string glyphReport();

    ShellAction key(int key);
    void mouseDown(int button, int x, int y); // 0 left, 1 middle, 2 right
    void mouseUp(int button, int x, int y);
    void mouseMove(int x, int y);
    void wheel(int clicks); // > 0: towards the target

    // Replays a --keys string (shell/common/key_string.h) through key(), the mouse and the wheel.
    // Throws InputError, naming the character and quoting a few around it, for a token that is
    // not one, a key this demo does not use, or anything after a quit key (q, <esc>); nothing
    // runs before the whole string is read. Returns the actions the runner should honour (an
    // offscreen runner ignores most).
    // `between`, when given, runs after each event (the live offscreen runner draws frames there).
    std::vector<ShellAction> replay(const std::string& keys,
                                    const std::function<void()>& between = {});

    // The demo's numbers (Demo::values) and a scene file given to it (Demo::open).
    std::vector<std::pair<std::string, double>> values() const;
    bool open(const std::string& path);

    const std::string& program() const { return program_; }
    bool helpShown() const { return help_; }
    const CourseStep* courseStep() const { return step_; }
    // Frames should keep coming: work runs in slices, a message shows, or the work ended during
    // the last frame (one more frame then shows its result: the text was laid out before it).
    bool animating() const { return working() || messageUntil_ > now(); }
    bool working() const { return animate_ || !progress_.empty() || settle_; }
    // The lines of the last frame's text panel, the message and the progress line shown.
    std::vector<std::string> textShown() const;
    // Presses each key the demo declares, from its starting state (reset before each), ten times
    // (space three), and after each press reads the overlay in both languages. One line per
    // fault: "dead KEY" (a declared key the demo refused), "nan KEY: LINE" (a line showing NaN or
    // an infinity); "keys-checked N" last. For the key test (offscreen --check-keys).
    std::string checkKeys();
    // The screenshot's file name for the next `s` (program-NNN.png, not yet on disk).
    std::string nextScreenshotName() const;

    static constexpr int textPanelShapes = 4; // the text panel's widths tried (reflowTextPanel)

  private:
    struct TextItem {
        std::string text;
        double size;
        Rgba colour;
        Weight weight;
    };
    void declareDemoKeys(); // fills demoKeys_; throws std::logic_error on a shell's key
    void layOutFrame(bool capture);
    std::vector<TextItem> panelItems();
    int fillTextPanel(const std::vector<TextItem>& items, double maxText, double maxHeight,
                      double pad);
    Layout reflowTextPanel(const std::vector<PanelRequest>& others, const ScreenRect& subject,
                           double margin, double pad, double gap);
    ScreenRect subjectOnScreen() const;
    void drawOverlay(bool capture);
    std::string hintText() const;
    std::vector<KeyHelp> sharedKeys() const;
    ShellAction shared(int sharedIndex, int key);

    std::unique_ptr<Demo> demo_;
    std::string program_;
    const CourseStep* step_ = nullptr;
    bool help_ = false;
    int dragButton_ = -1, pressX_ = 0, pressY_ = 0, lastX_ = 0, lastY_ = 0;
    bool dragged_ = false;
    bool keyUnused_ = false;          // the last key was neither shared nor used by the demo
    std::vector<int> demoKeys_;       // the key codes the demo declares (Demo::keys)
    bool settle_ = false;             // the work ended during the last frame: one more frame
    double lastWork_ = -1e300;        // when a frame last began with work running (now())
    std::vector<TextItem> panelText_; // the text panel of this frame, wrapped to its width
    std::vector<std::string>
        progressSeen_; // each progress line drawn so far, in order (100 at most)
    // The text panel's and the hint's places: the largest they took on this screen (width,
    // height, text scale)
    std::array<double, 3> reservedFor_{0, 0, 0};
    std::array<std::array<double, 2>, textPanelShapes> reserved_{}; // per shape: width, height
    double textPanelW_ = 0, textPanelH_ = 0;
    int shapeKept_ = -1; // the text panel's shape chosen on this screen (reflowTextPanel)
    double reservedHintW_ = 0, hintW_ = 0,
           reservedProgressW_ = 0; // the hint's width kept, and this frame's
    int framingChanges_ = 0;       // frames whose subject rectangle moved from the frame before
    double smallestText_ = 0;
    bool subjectWhole_ = false; // the subject is the whole view (seen from inside)
    glm::dvec4 drawn_{1e300, 1e300, -1e300, -1e300}; // Painter::drawn of the last frame
};

} // namespace rad
