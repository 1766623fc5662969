// The camera as matrices (course step 8: the Z-buffer display): world -> view -> clip, named for
// what they map, so a product reads right to left: clipFromWorld = clipFromView * viewFromWorld.
// Also the two mouse moves of every demo (orbit about the target, zoom towards it) and the
// command line's camera text.
#pragma once

#include "core/display/camera.h"

#include <string>

namespace rad {

struct DepthRange {
    double near = 0.01, far = 100; // distances along the view direction, scene units
};

glm::dmat4 viewFromWorld(const Camera& camera);
// A perspective projection; aspect = width / height of the viewport.
glm::dmat4 clipFromView(const Camera& camera, double aspect, const DepthRange& depth);
glm::dmat4 clipFromWorld(const Camera& camera, double aspect, const DepthRange& depth);

// Near and far planes that enclose the box seen from the camera, keeping the depth precision
// (near >= far / 10^4).
DepthRange depthRangeFor(const Camera& camera, const Bounds& box);

// Turns the eye about the target: yaw about the up vector, pitch about the camera's right
// (radians), never past the poles.
void orbit(Camera& camera, double yaw, double pitch);
// Moves the eye towards (factor < 1) or away from (factor > 1) the target.
void zoom(Camera& camera, double factor);

} // namespace rad
