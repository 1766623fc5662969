// What a window shows of step 13's second pass (demo 13), GL-free: the two-pass picture filled
// in a slice of rows at a time between frames, started again when the camera, the window's size
// or the first pass behind it changes; and the ray tree of a clicked pixel, with what it shows
// that the drawing alone would not.
#pragma once

#include "core/display/camera.h"
#include "core/display/tonemap.h"
#include "core/io/image.h"
#include "core/render/two_pass.h"

#include <vector>

namespace rad {

class TwoPassPicture {
  public:
    // The picture of `renderer` (may be null: nothing to trace yet) from `camera`, width x height
    // pixels; starts over (no row traced) when any of them differs from the picture under way.
    // Returns true when it started over.
    bool follow(const TwoPassRenderer* renderer, const Camera& camera, int width, int height);
    // Traces rows in slices of 16 until `seconds` of the wall clock are spent (at least one
    // slice; all the rows when seconds is infinite) and tone-maps them into bytes(). Returns the
    // rows traced by this call.
    int trace(double seconds, const Tonemap& tonemap);

    bool done() const { return rows_ >= options_.height; }
    int rows() const { return rows_; } // rows traced, from the top
    double rays() const { return rays_; }
    const TwoPassOptions& options() const { return options_; }
    // The traced rows tone-mapped, RGBA, top row first; alpha 0 where the eye ray met nothing.
    const Image8& bytes() const { return bytes_; }

  private:
    const TwoPassRenderer* renderer_ = nullptr;
    Camera camera_;
    TwoPassOptions options_;
    ImageF radiance_;
    Image8 bytes_;
    int rows_ = 0;
    double rays_ = 0;
};

// The ray tree of one pixel (TwoPassRenderer::rayTree), and a word on it where the drawing alone
// would puzzle.
struct PixelRayTree {
    enum Note {
        none,
        backOut, // a reflection heads back towards the eye and leaves the room through its opening
        escaped, // a branch leaves the room: it meets nothing and adds nothing
    };
    std::vector<RaySegment> segments;
    Note note = none;
    int firstDiffuse = -1; // the first segment that ends where the solution was read, or -1
};

// The tree of the ray from `eye` along d (need not be unit); with no renderer yet, the eye ray
// alone, to the point eye + d, so that it can be drawn until a solution can trace it.
PixelRayTree pixelRayTree(const TwoPassRenderer* renderer, const point3& eye, const vec3& d,
                          const TwoPassOptions& options);

} // namespace rad
