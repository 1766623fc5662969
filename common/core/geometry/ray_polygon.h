// Ray casting (course step 1's visibility H, the Monte-Carlo form factor, the Nusselt grid, the
// picking of an element): where the ray o + t d meets a convex polygon. One rule for every caller:
//  - the interval of t is open, (tMin, tMax), and the caller's: tMin > 0 keeps a ray from hitting
//    the surface it leaves (scaled to the scene, e.g. 1e-9 of its diagonal for a unit d); tMax is
//    the nearest hit found so far, or 1 for the segment from o to o + d;
//  - a ray parallel to the plane (d . n exactly 0) misses; a nearly parallel one is left to the
//    interval (its t is far);
//  - the polygon is closed: a point on an edge is inside, so a ray through an edge that two
//    polygons share hits both (the nearer one is kept). `edgeSlack`, in scene units (0 unless
//    the caller's vertices are rounded), moves every edge that far outwards.
#pragma once

#include "core/geometry/polygon.h"

#include <optional>
#include <span>
#include <vector>

namespace rad {

// The t of the point where o + t d, tMin < t < tMax, meets the convex polygon `vertices`
// (counter-clockwise about the unit `normal`), or nothing. Both sides of the polygon are hit.
inline std::optional<double> rayHitsConvexPolygon(std::span<const point3> vertices,
                                                  const vec3& normal, const point3& o,
                                                  const vec3& d, double tMin, double tMax,
                                                  double edgeSlack = 0) {
    // The ray meets the polygon's plane at t ...
    const double denom = glm::dot(normal, d);
    if (denom == 0) return std::nullopt;
    const double t = glm::dot(normal, vertices[0] - o) / denom;
    if (t <= tMin || t >= tMax) return std::nullopt;
    // ... inside the polygon: on the inner side of every edge (counter-clockwise about n).
    const point3 x = o + t * d;
    const size_t n = vertices.size();
    for (size_t e = 0; e < n; ++e) {
        const point3& a = vertices[e];
        const point3& b = vertices[(e + 1) % n];
        const double side = glm::dot(glm::cross(b - a, x - a), normal); // |b - a| x distance
        if (side < 0 && (edgeSlack == 0 || side < -edgeSlack * glm::length(b - a)))
            return std::nullopt;
    }
    return t;
}

inline std::optional<double> rayHitsConvexPolygon(const Polygon& polygon, const point3& o,
                                                  const vec3& d, double tMin, double tMax,
                                                  double edgeSlack = 0) {
    return rayHitsConvexPolygon(polygon.vertices, polygon.normal, o, d, tMin, tMax, edgeSlack);
}

// The first polygon a ray o + t d (t > tMin) hits, or -1; `hitT` gets its t. Polygons flagged in
// `ignore` (may be empty) are not tested.
int firstHit(const std::vector<Polygon>& polygons, const point3& o, const vec3& d, double tMin,
             double& hitT, const std::vector<char>& ignore = {});

} // namespace rad
