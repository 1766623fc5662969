// The replay of an offscreen --keys string through the same handlers a window's events reach,
// and the mouse and the wheel it drives (orbit, zoom, click).
#include "core/base/error.h"
#include "core/display/camera_matrices.h"
#include "shell/common/key_string.h"
#include "shell/common/shell.h"

#include <cmath>
#include <cstdlib>

namespace rad {

void Shell::mouseDown(int button, int x, int y) {
    dragButton_ = button;
    pressX_ = lastX_ = x;
    pressY_ = lastY_ = y;
    dragged_ = false;
}

void Shell::mouseUp(int button, int x, int y) {
    if (button == 0 && dragButton_ == 0 && !dragged_) demo_->click(*this, x, y);
    dragButton_ = -1;
}

void Shell::mouseMove(int x, int y) {
    if (dragButton_ < 0) return;
    int dx = x - lastX_, dy = y - lastY_;
    if (std::abs(x - pressX_) + std::abs(y - pressY_) > 3) dragged_ = true;
    lastX_ = x, lastY_ = y;
    if (!dragged_) return;
    if (dragButton_ == 0) orbit(camera_, -dx * 0.008, dy * 0.008);
    if (dragButton_ == 2) zoom(camera_, std::exp(dy * 0.005));
}

void Shell::wheel(int clicks) {
    zoom(camera_, std::pow(0.9, clicks));
}

std::vector<ShellAction> Shell::replay(const std::string& keys,
                                       const std::function<void()>& between) {
    // Every token is read and checked before the first one runs
    const std::vector<KeyEvent> events = parseKeyString(keys);
    const auto fail = [&](const KeyEvent& e, const std::string& why) {
        throw InputError(keyStringError(keys, e.at, why));
    };
    // A quit ends the replay: a key after it would never run
    for (size_t e = 0; e + 1 < events.size(); ++e)
        if (events[e].kind == KeyEvent::Kind::key &&
            (events[e].key == 'q' || events[e].key == key::escape))
            fail(events[e + 1], "'" + events[e + 1].shown + "' comes after the quit key '" +
                                    events[e].shown + "': it would never run");
    std::vector<ShellAction> actions;
    for (const KeyEvent& e : events) {
        switch (e.kind) {
        case KeyEvent::Kind::orbit:
            mouseDown(0, 0, 0);
            mouseMove(e.x, e.y);
            mouseUp(0, e.x, e.y);
            break;
        case KeyEvent::Kind::click:
            // The pixel as a window would show it: laid out as the frame drawn before the click
            if (text_) layOutFrame(false);
            mouseDown(0, e.x, e.y);
            mouseUp(0, e.x, e.y);
            break;
        case KeyEvent::Kind::zoom:
            wheel(e.x);
            break;
        case KeyEvent::Kind::key: {
            const ShellAction a = e.key < 0 ? ShellAction::none : key(e.key);
            if (e.key < 0 || keyUnused_)
                fail(e, "key '" + e.shown + "' does nothing in this demo (h lists its keys)");
            if (a != ShellAction::none) actions.push_back(a);
            break;
        }
        }
        if (between) between();
    }
    return actions;
}

} // namespace rad
