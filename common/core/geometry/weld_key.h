// Vertex welding: points closer than a quantum are one vertex. The quantum is a fixed fraction of
// the scene's size (1e-9 of its diagonal), so a scene welds the same in millimetres as in metres,
// and every part of the suite that finds a vertex by its position (the mesher, adaptive
// subdivision, the hierarchy's leaf mesh, the display's level of detail, the contact cuts) rounds
// it on the same grid.
#pragma once

#include "core/geometry/math.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace rad {

// A position rounded to the grid of `quantum`: equal keys are one vertex.
using WeldKey = std::tuple<long long, long long, long long>;

inline WeldKey weldKey(const point3& p, double quantum) {
    return {std::llround(p.x / quantum), std::llround(p.y / quantum), std::llround(p.z / quantum)};
}

// The quantum for a scene whose bounding box has `diagonal`: `fraction` of it (1e-9, far below
// any element and far above double's rounding of coordinates of that size). The floor only keeps
// a degenerate scene (a point, diagonal 0) from dividing by zero; at 1e-12 it leaves the grid
// relative for any scene down to a diagonal of 1e-3 units (a floor of 1e-9 would already coarsen
// it for a box under one unit across, as one of a metre's scene in metres).
inline double weldQuantum(double diagonal, double fraction = 1e-9) {
    return std::max(1e-12, diagonal * fraction);
}

} // namespace rad
