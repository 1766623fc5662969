#include "core/formfactors/lambert.h"

#include "core/geometry/polygon.h"

#include <cmath>

namespace rad {

std::vector<point3> clipToHalfSpace(const std::vector<point3>& poly, const point3& p,
                                    const vec3& n) {
    std::vector<point3> out;
    for (size_t i = 0; i < poly.size(); ++i) {
        const point3& a = poly[i];
        const point3& b = poly[(i + 1) % poly.size()];
        double da = glm::dot(a - p, n), db = glm::dot(b - p, n);
        if (da >= 0) out.push_back(a);
        if ((da >= 0) != (db >= 0)) out.push_back(a + (b - a) * (da / (da - db)));
    }
    return out;
}

double pointToPolygon(const point3& p, const vec3& n, const std::vector<point3>& polygon) {
    // Only the front of the polygon emits towards p.
    vec3 polyNormal = newellNormal(polygon);
    if (glm::dot(polyNormal, p - polygon[0]) <= 0) return 0;
    std::vector<point3> visible = clipToHalfSpace(polygon, p, n);
    if (visible.size() < 3) return 0;
    double sum = 0;
    for (size_t k = 0; k < visible.size(); ++k) {
        vec3 r0 = visible[k] - p, r1 = visible[(k + 1) % visible.size()] - p;
        vec3 c = glm::cross(r0, r1);
        double len = glm::length(c);
        if (len == 0) continue; // an edge through p, or a repeated vertex: it subtends no angle
        double beta = std::atan2(len, glm::dot(r0, r1));
        sum += beta * glm::dot(n, c) / len;
    }
    // The sum is positive for vertices clockwise as seen from p; a polygon whose front faces p
    // runs counter-clockwise seen from p, so its sum is negative (docs/ANALYTIC.md §1(e)).
    return -sum / (2 * pi);
}

} // namespace rad
