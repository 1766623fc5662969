#include "core/geometry/polygon_shapes.h"

namespace rad {

Polygon makeRectangle(const point3& c, const vec3& a, const vec3& b, double wa, double wb) {
    Polygon p;
    vec3 u = a * (wa / 2), v = b * (wb / 2);
    p.vertices = {c - u - v, c + u - v, c + u + v, c - u + v};
    p.init();
    return p;
}

bool segmentCrossesPolygon(const point3& p, const point3& q, const Polygon& poly) {
    double dp = glm::dot(p - poly.centroid, poly.normal),
           dq = glm::dot(q - poly.centroid, poly.normal);
    if (dp * dq >= 0) return false; // both ends on one side of the plane
    point3 x = p + (q - p) * (dp / (dp - dq));
    for (size_t k = 0; k < poly.vertices.size(); ++k) {
        const point3 &a = poly.vertices[k], &b = poly.vertices[(k + 1) % poly.vertices.size()];
        if (glm::dot(glm::cross(b - a, x - a), poly.normal) < 0) return false;
    }
    return true;
}

} // namespace rad
