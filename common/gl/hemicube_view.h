// Drawing a hemicube's cells for the demos of steps 3 to 6: every cell as a quad, on the cube
// around the point (folded) or laid flat as the unfolded cross of core/formfactors/hemicube.h (half
// size, centred on the point), each in the colour the caller gives it.
#pragma once

#include "core/formfactors/hemicube.h"
#include "gl/painter.h"

#include <functional>

namespace rad {

struct HemicubeView {
    bool unfolded = false; // the cross in the tangent plane instead of the cube
    bool gridLines = true; // thin dark cell borders (only drawn up to R = 16)
    double size = 1;       // half the cube's edge in world units
};

// Queues the cells of `cube` at `frame` (world), colour(face, i, j) for each.
void drawHemicubeCells(Painter& painter, const Hemicube& cube, const TangentFrame& frame,
                       const HemicubeView& view,
                       const std::function<Rgba(HemicubeFace, int, int)>& colour);

// A distinct, stable colour for an item id (0: nothing, dark).
Rgba itemColour(uint32_t id);

} // namespace rad
