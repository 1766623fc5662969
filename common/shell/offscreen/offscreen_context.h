// An OSMesa OpenGL 3.3 core context drawing into memory: the headless provider (CI, batch work).
#pragma once

#include "core/io/image.h"
#include "gl/context_check.h"

#include <memory>

namespace rad {

class OffscreenContext {
  public:
    // Creates the context, makes it current and checks that it draws; throws GlContextError.
    OffscreenContext(int width, int height);
    ~OffscreenContext();
    OffscreenContext(const OffscreenContext&) = delete;
    OffscreenContext& operator=(const OffscreenContext&) = delete;

    void resize(int width, int height); // keeps the context, changes the default framebuffer
    Image8 readPixels() const;          // the default framebuffer, top row first
    int width() const { return width_; }
    int height() const { return height_; }
    const GlInfo& info() const { return info_; }

    static constexpr int maxSize = 16384; // OSMesa's limit per side

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    int width_ = 0, height_ = 0;
    GlInfo info_;
};

} // namespace rad
