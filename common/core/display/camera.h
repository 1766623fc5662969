// A pinhole camera: where the eye is, what it looks at, and how wide it sees.
#pragma once

#include "core/geometry/math.h"

namespace rad {

struct Camera {
    point3 eye{0, 0, 5};     // position, scene units
    point3 target{0, 0, 0};  // a point the camera looks at
    vec3 up{0, 1, 0};        // roughly up; need not be orthogonal to the view direction
    double fovYDegrees = 45; // vertical field of view

    vec3 forward() const { return glm::normalize(target - eye); }
};

struct Bounds {
    point3 lo{1e300, 1e300, 1e300};
    point3 hi{-1e300, -1e300, -1e300};
    void add(const point3& p) { lo = glm::min(lo, p), hi = glm::max(hi, p); }
    point3 centre() const { return 0.5 * (lo + hi); }
    double diagonal() const { return glm::length(hi - lo); }
};

// A camera that sees the whole box from the front (+z side), looking down -z.
Camera fitCamera(const Bounds& box, double fovYDegrees = 45);

} // namespace rad
