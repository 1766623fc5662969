// A row of small pictures under a caption (step 7: the box after sweeps 1, 2 and 3), each kept
// as it was when it was set, so a student compares states side by side. A slot not set yet is
// drawn black; every slot is framed and numbered from 1. Needs a current GL 3.3 core context.
#pragma once

#include "core/io/image.h"
#include "gl/image_quad.h"
#include "gl/painter.h"
#include "gl/text.h"

#include <memory>
#include <string>
#include <vector>

namespace rad {

class ImageStrip {
  public:
    explicit ImageStrip(int slots);

    void clear(); // every slot back to black
    // The picture of slot k (from 0); throws std::out_of_range for a slot the strip has not.
    void set(int slot, const Image8& image);

    // Draws the caption (text of `textSize` pixels, wrapped to w) at the top of the rectangle (x,
    // y, w, h) of a viewWidth x viewHeight viewport, origin top left, then the slots, square and
    // side by side, as large as the rectangle allows. Flushes the painter; the text is queued.
    void draw(Painter& paint, TextRenderer& text, const std::string& caption, double x, double y,
              double w, double h, double textSize, int viewWidth, int viewHeight) const;

  private:
    std::vector<std::unique_ptr<ImageQuad>> quads_;
    std::vector<bool> set_;
};

} // namespace rad
