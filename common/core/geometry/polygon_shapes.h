// Small polygons the demos build and probe: a rectangle from its centre and two axes, and the
// visibility test H of a segment against a convex polygon.
#pragma once

#include "core/geometry/polygon.h"

namespace rad {

// The rectangle centred at c with sides along the unit vectors a (length wa) and b (length wb),
// counter-clockwise about its normal a x b (so its front faces a x b). Derived fields set.
Polygon makeRectangle(const point3& c, const vec3& a, const vec3& b, double wa, double wb);
inline Polygon makeSquare(const point3& c, const vec3& a, const vec3& b, double side) {
    return makeRectangle(c, a, b, side, side);
}

// True when the open segment p-q crosses the convex polygon (H = 0 for the pair p, q).
bool segmentCrossesPolygon(const point3& p, const point3& q, const Polygon& convex);

} // namespace rad
