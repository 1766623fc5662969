// The frame of a receiving point (course steps 2 to 6): the hemisphere, the hemicube and the
// Monte-Carlo directions are all laid out in it.
#pragma once

#include "core/geometry/math.h"

namespace rad {

// An orthonormal frame at a point: u, v span the tangent plane, n is the normal; u x v = n.
struct TangentFrame {
    point3 origin{0, 0, 0};
    vec3 u{1, 0, 0}, v{0, 1, 0}, n{0, 0, 1};

    vec3 toLocal(const point3& world) const; // world point -> (x, y, z) in this frame
    point3 toWorld(const vec3& local) const; // (x, y, z) in this frame -> world point
};

// A frame at p with normal n (normalised here): u is chosen from the world axis least aligned
// with n, then turned by `angle` radians about n (0: no turn).
TangentFrame tangentFrame(const point3& p, const vec3& n, double angle = 0);

} // namespace rad
