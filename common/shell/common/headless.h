// A headless OpenGL 3.3 core context drawing into memory: what the command line, the tests, the
// benchmarks and the offscreen twins of the demos draw into (CI, batch work). They ask for one
// here and never name its provider. Each provider library defines makeHeadlessContext and
// maxHeadlessSize once, and rad_shell_offscreen holds one of them per build (RAD_HEADLESS): OSMesa
// (shell/offscreen/offscreen_context.cpp) or EGL (shell/egl/egl_context.cpp), never both (the GL
// provider trap, docs/DESIGN.md §5: two providers in one program and one draws nothing).
#pragma once

#include "core/io/image.h"
#include "gl/context_check.h"

#include <memory>
#include <string>

namespace rad {

class HeadlessContext {
  public:
    virtual ~HeadlessContext() = default;

    virtual void resize(int width, int height) = 0; // keeps the context, resizes its framebuffer
    virtual Image8 readPixels() const = 0;          // defaultFramebuffer(), top row first
    virtual int width() const = 0;
    virtual int height() const = 0;
    virtual const GlInfo& info() const = 0; // what verifyContext found
};

// Creates a context of width x height pixels, makes it current and checks that it draws
// (gl/context_check.h); throws GlContextError, also for a size outside 1 .. maxHeadlessSize().
std::unique_ptr<HeadlessContext> makeHeadlessContext(int width, int height);

// The largest side this provider's context takes, pixels.
int maxHeadlessSize();

// What this provider can draw on, for `radiosity --list-devices`: one line per EGL device with
// the vendor and renderer of a context made on it, or the one software device of OSMesa.
std::string headlessDevices();

} // namespace rad
