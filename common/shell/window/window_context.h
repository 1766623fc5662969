// A freeglut window with an OpenGL 3.3 core context: the interactive provider (libGL).
#pragma once

#include "core/io/image.h"
#include "gl/context_check.h"

#include <string>

namespace rad {

struct WindowOptions {
    std::string title = "radiosity"; // window title
    int width = 1280, height = 720;  // initial size in pixels
    std::string program;             // this program's name, for messages
    std::string offscreenTwin;       // the program to suggest when there is no display
    bool fullscreen = false;         // open at the screen's size, already full screen
    int x = -1, y = -1; // where the window's frame goes (-1: the window manager's choice)
    // The window shows what the screen held under it until its first frame (no background of its
    // own): the previous course step's last frame, during a hand-over (run_window.cpp)
    bool keepScreen = false;
};

// Initialises freeglut, opens the window, makes its context current and checks that it draws.
// With no display it prints one line naming the offscreen twin and exits with status 2; a
// context that does not draw prints why and exits with status 3. Returns the window id.
int openWindow(int& argc, char** argv, const WindowOptions& options);

// Full screen on or off: through the window manager (_NET_WM_STATE) where it offers that, as the
// window opened; else freeglut's glutFullScreen / glutLeaveFullScreen.
void setFullScreen(bool on);

// The screen's size in pixels (after openWindow).
int screenWidth();
int screenHeight();

// Reads the back buffer of the current window (before glutSwapBuffers), top row first.
Image8 readWindowPixels(int width, int height);

} // namespace rad
