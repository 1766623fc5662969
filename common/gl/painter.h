// Shapes for the demos' own drawings: lines of a given pixel width, points, triangles, convex
// polygons and arrows, in 3D (through a clipFromWorld matrix) or in 2D (pixels, origin at the
// top left, y down). Shapes are queued and drawn together by flush(), in the order given.
// Colours are display values (sRGB in [0,1]) with alpha. Needs a current GL 3.3 core context.
#pragma once

#include "core/geometry/math.h"
#include "gl/gl.h"

#include <vector>

namespace rad {

struct Rgba {
    float r = 1, g = 1, b = 1, a = 1;
    Rgba() = default;
    constexpr Rgba(float r_, float g_, float b_, float a_ = 1) : r(r_), g(g_), b(b_), a(a_) {}
    Rgba(const Rgb& c, float a_ = 1) : r(float(c.r)), g(float(c.g)), b(float(c.b)), a(a_) {}
    Rgba withAlpha(float a_) const { return {r, g, b, a_}; }
};

struct FlushOptions {
    bool depthTest = true;  // hide what is behind (3D); off for 2D overlays
    bool depthWrite = true; // off for translucent layers drawn over opaque ones
};

class Painter {
  public:
    Painter();
    ~Painter();
    Painter(const Painter&) = delete;
    Painter& operator=(const Painter&) = delete;

    // Start a 3D layer: shapes are world points seen through clipFromWorld in a viewport of
    // width x height pixels (for line widths and point sizes).
    void begin3D(const glm::dmat4& clipFromWorld, int width, int height);
    // Start a 2D layer in pixels of a width x height viewport (origin top left, y down).
    void begin2D(int width, int height);

    void line(const point3& a, const point3& b, const Rgba& colour, double widthPx = 2);
    void point(const point3& p, const Rgba& colour, double sizePx = 8); // a disc facing the viewer
    void triangle(const point3& a, const point3& b, const point3& c, const Rgba& colour);
    void quad(const point3& a, const point3& b, const point3& c, const point3& d,
              const Rgba& colour);
    void polygon(const std::vector<point3>& convex, const Rgba& colour); // a fan
    void outline(const std::vector<point3>& loop, const Rgba& colour, double widthPx = 2);
    void arrow(const point3& from, const point3& to, const Rgba& colour, double widthPx = 3);
    // 2D conveniences (pixels): a filled rectangle and its frame.
    void rect(double x, double y, double w, double h, const Rgba& colour);
    void frame(double x, double y, double w, double h, const Rgba& colour, double widthPx = 2);

    // Where a world point lands, in pixels (top-left origin); false when behind the eye.
    bool toPixels(const point3& p, vec2& pixel) const;
    const glm::dmat4& clipFromWorld() const { return clipFromWorld_; }

    // The pixel box (x0, y0, x1, y1; top-left origin, within the viewport) of every 3D shape
    // queued since resetDrawn(), clipped to the viewport: what the layout test checks the
    // overlays against. Empty (x0 > x1) when none.
    void resetDrawn() { drawn_ = {1e300, 1e300, -1e300, -1e300}; }
    glm::dvec4 drawn() const { return drawn_; }

    // Draws the queued shapes into the bound framebuffer and empties the queue.
    void flush(const FlushOptions& options = {});

  private:
    struct Vertex {
        float x, y, z, w; // clip coordinates
        float r, g, b, a;
    };
    glm::dvec4 clip(const point3& p) const;
    void clipTriangle(const glm::dvec4& a, const glm::dvec4& b, const glm::dvec4& c,
                      const Rgba& colour);
    void emit(const glm::dvec4& c, const Rgba& colour);

    glm::dmat4 clipFromWorld_{1.0};
    int width_ = 1, height_ = 1;
    bool twoD_ = false;
    glm::dvec4 drawn_{1e300, 1e300, -1e300, -1e300};
    std::vector<Vertex> vertices_;
    GLuint program_ = 0, vao_ = 0, vbo_ = 0;
};

} // namespace rad
