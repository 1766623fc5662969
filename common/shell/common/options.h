// The options of a demo program. The window and its offscreen twin share them, except --out
// (offscreen only) and --fullscreen (window only):
//   --out FILE.png      the image to write (offscreen, required)
//   --size WxH          viewport size in pixels (default 1280x720)
//   --keys "KEYS"       keys replayed at start through the shell's key handler (see Shell::replay)
//   --lang fr|en        the overlay's language (default fr, the course's)
//   --fullscreen        open full screen (window)
//   --quit-after-frames N  quit after drawing N frames (window; for tests)
//   --layout FILE       also write the frame's layout: the subject's and every overlay's
//                       rectangle and the smallest text size, and the text shown (offscreen;
//                       for the layout test)
//   --live              run as in a window (offscreen): work in slices between frames, frames
//                       drawn after each key until the work ends (at most 120 s), Esc timed as
//                       in a window (for the tests of what a window shows)
//   --check-keys        print what pressing each declared key does (Shell::checkKeys; offscreen)
//   --values FILE       also write the step's numbers at full precision, "name value" a line
//                       (offscreen; Demo::values, compared with the web build's)
#pragma once

#include "shell/common/demo.h"

#include <string>

namespace rad {

struct ShellOptions {
    std::string out;
    std::string layout; // offscreen: the layout report's file (Shell::layoutReport)
    std::string values; // offscreen: the numbers' file (Demo::values)
    int width = 1280, height = 720;
    std::string keys;
    Language language = Language::fr;
    bool fullscreen = false;
    int quitAfterFrames = 0; // 0: never
    bool help = false;
    bool live = false, checkKeys = false; // offscreen
};

// Throws InputError naming the option at fault.
ShellOptions parseShellOptions(int argc, char** argv, bool offscreen);
std::string shellUsage(const std::string& program, bool offscreen);

// This program's course-step name: argv[0]'s file name without "-offscreen".
std::string programName(const char* argv0);

} // namespace rad
