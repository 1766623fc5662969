// A small picture inside a demo's window: an 8-bit image (a matrix of form factors, an item
// buffer) uploaded as a texture and drawn on a rectangle of pixels, each image pixel a sharp
// square (nearest filtering), so a student can count cells. Needs a current GL 3.3 core context.
#pragma once

#include "core/io/image.h"
#include "gl/gl.h"

namespace rad {

class ImageQuad {
  public:
    ImageQuad();
    ~ImageQuad();
    ImageQuad(const ImageQuad&) = delete;
    ImageQuad& operator=(const ImageQuad&) = delete;

    // Replaces the picture (top row first, as Image8 stores it).
    void set(const Image8& image);
    // Draws it over what is there (no depth test), on the rectangle (x, y, w, h) in pixels of a
    // viewport of viewWidth x viewHeight, origin top left. Nothing before the first set().
    void draw(double x, double y, double w, double h, int viewWidth, int viewHeight) const;

  private:
    GLuint program_ = 0, vao_ = 0, texture_ = 0;
    GLint rectLoc_ = -1;
    bool empty_ = true;
};

} // namespace rad
