#include "core/geometry/polygon_shapes.h"

#include "core/geometry/ray_polygon.h"

namespace rad {

Polygon makeRectangle(const point3& c, const vec3& a, const vec3& b, double wa, double wb) {
    Polygon p;
    vec3 u = a * (wa / 2), v = b * (wb / 2);
    p.vertices = {c - u - v, c + u - v, c + u + v, c - u + v};
    p.init();
    return p;
}

bool segmentCrossesPolygon(const point3& p, const point3& q, const Polygon& poly) {
    return rayHitsConvexPolygon(poly, p, q - p, 0, 1).has_value();
}

} // namespace rad
