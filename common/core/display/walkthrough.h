// The walkthrough of a solved scene (course step 8: "moving the viewer needs no new solution"):
// the eye and the point it looks at move together, like a visitor walking through the building.
// Pure camera arithmetic; the demos bind it to the arrow keys (shell/common/walk_keys.h).
#pragma once

#include "core/display/camera.h"

namespace rad {

// Steps `distance` (scene units, < 0 backwards) along the view direction, kept horizontal
// (perpendicular to the camera's up), so walking never climbs into the ceiling.
void walk(Camera& camera, double distance);
// Turns the view about the up vector through the eye by `radians` (> 0: to the left).
void turn(Camera& camera, double radians);
// Moves eye and target together along the up vector (> 0: up).
void rise(Camera& camera, double distance);

} // namespace rad
