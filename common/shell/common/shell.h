// The part of the shell that both runners share: it owns the demo, turns keys and mouse moves
// into the demo's callbacks or the shared actions, draws a frame (demo, then the overlay), and
// replays an offscreen --keys string through the very same key handler.
#pragma once

#include "shell/common/course.h"
#include "shell/common/demo.h"

#include <string>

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
    void resize(int width, int height);
    // Draws one frame into the bound framebuffer (cleared first).
    void render();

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
    std::vector<ShellAction> replay(const std::string& keys);

    const std::string& program() const { return program_; }
    const CourseStep* courseStep() const { return step_; }
    bool animating() const { return animate_ || messageUntil_ > now(); }
    // The screenshot's file name for the next `s` (program-NNN.png, not yet on disk).
    std::string nextScreenshotName() const;

  private:
    void drawOverlay();
    std::vector<KeyHelp> sharedKeys() const;

    std::unique_ptr<Demo> demo_;
    std::string program_;
    const CourseStep* step_ = nullptr;
    bool help_ = false;
    int dragButton_ = -1, pressX_ = 0, pressY_ = 0, lastX_ = 0, lastY_ = 0;
    bool dragged_ = false;
    bool keyUnused_ = false; // the last key was neither shared nor used by the demo
};

} // namespace rad
