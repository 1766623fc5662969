// The walkthrough keys shared by the demos that let the viewer walk through a solved scene:
// ↑ / ↓ forward / back, ← / → turn, page up / page down rise / sink (core/display/walkthrough.h).
#pragma once

#include "core/display/walkthrough.h"
#include "shell/common/demo.h"

#include <vector>

namespace rad {

// Moves the camera for a walkthrough key; false when `k` is not one. `stride`: scene units per
// press (a room-sized step: a tenth of the scene's size suits most scenes).
inline bool walkKey(Camera& camera, int k, double stride) {
    constexpr double turnStep = 0.1; // radians per press (about 6 degrees)
    switch (k) {
    case key::up:
        walk(camera, stride);
        return true;
    case key::down:
        walk(camera, -stride);
        return true;
    case key::left:
        turn(camera, turnStep);
        return true;
    case key::right:
        turn(camera, -turnStep);
        return true;
    case key::pageUp:
        rise(camera, stride / 2);
        return true;
    case key::pageDown:
        rise(camera, -stride / 2);
        return true;
    default:
        return false;
    }
}

// Their lines in the help.
inline std::vector<KeyHelp> walkKeyHelp() {
    return {{"<up> <down>", "avancer / reculer", "walk forward / back"},
            {"<left> <right>", "tourner à gauche / à droite", "turn left / right"},
            {"<pgup> <pgdn>", "monter / descendre", "rise / sink"}};
}

} // namespace rad
