// Clipping a triangle in homogeneous clip coordinates (Sutherland and Hodgman), for a GPU whose
// own clipping cannot be relied on: the web build's hemicube (gl/hemicube_renderer.cpp) clips on
// the CPU the triangles that reach far outside a face, which SwiftShader's guard band loses
// (a face's triangles that cross the eye's plane reach window coordinates of 10^4 cells).
//
// The region kept is |x| <= g w, |y| <= g w, z >= -w (OpenGL's near plane): with g > 1 the cuts at
// the sides lie outside the viewport, so they change no cell; the cut at the near plane is where
// the GPU would cut. Each corner carries the point it came from (any affine attribute): a corner
// made on a plane is the same mix of its edge's two points as of their clip coordinates, which a
// linear transform keeps.
#pragma once

#include "core/geometry/math.h"

#include <glm/vec4.hpp>

#include <array>
#include <vector>

namespace rad {

struct ClipCorner {
    glm::dvec4 clip; // clip coordinates
    point3 point;    // what was transformed into them (local or world coordinates)
};

// True when the corner lies in the region; for a triangle, when all of it does (nothing to cut).
bool insideGuard(const glm::dvec4& clip, double guard);
bool insideGuard(const std::array<ClipCorner, 3>& triangle, double guard);

// The part of the triangle in the region, as a convex polygon of 0 or 3 to 9 corners in the
// triangle's order (so its facing is kept).
std::vector<ClipCorner> clipToGuard(const std::array<ClipCorner, 3>& triangle, double guard);

} // namespace rad
