#include "core/formfactors/hemisphere.h"

#include "core/formfactors/lambert.h"
#include "core/geometry/polygon.h"
#include "core/geometry/ray_polygon.h"

#include <cmath>
#include <limits>

namespace rad {

NusseltProjection projectNusselt(const TangentFrame& frame, const std::vector<point3>& polygon,
                                 int pointsPerEdge) {
    NusseltProjection out;
    // Only the front of the polygon, and only its part above the tangent plane, is seen.
    if (glm::dot(newellNormal(polygon), frame.origin - polygon[0]) <= 0) return out;
    std::vector<point3> visible = clipToHalfSpace(polygon, frame.origin, frame.n);
    if (visible.size() < 3) return out;
    // Project every vertex onto the unit hemisphere: the direction from the point.
    std::vector<vec3> dirs;
    for (const point3& p : visible) {
        vec3 d = frame.toLocal(p);
        double len = glm::length(d);
        if (len > 0) dirs.push_back(d / len);
    }
    double area = 0;
    for (size_t k = 0; k < dirs.size(); ++k) {
        vec3 a = dirs[k], b = dirs[(k + 1) % dirs.size()];
        double cosBeta = glm::dot(a, b);
        vec3 w = b - cosBeta * a;
        double wl = glm::length(w);
        double beta = std::atan2(wl, cosBeta);
        if (wl > 0) w /= wl;
        // Trace the great-circle arc from a to b and drop it onto the base disk.
        for (int s = 0; s < pointsPerEdge; ++s) {
            double t = beta * s / pointsPerEdge;
            vec3 q = std::cos(t) * a + std::sin(t) * w;
            out.onHemisphere.push_back(q);
            out.onDisk.push_back({q.x, q.y});
        }
        // The arc's share of the area enclosed on the disk, (1/2) closed integral of x dy - y dx.
        if (wl > 0) area += 0.5 * beta * glm::cross(a, w).z;
    }
    // Seen from the point, a front-facing polygon runs clockwise about n: the area comes out
    // negative.
    out.projectedArea = std::abs(area);
    out.formFactor = out.projectedArea / pi;
    return out;
}

double nusseltGridEstimate(const TangentFrame& frame, const std::vector<point3>& polygon, int N) {
    vec3 normal = newellNormal(polygon);
    double len = glm::length(normal);
    if (len == 0 || glm::dot(normal, frame.origin - polygon[0]) <= 0) return 0;
    normal /= len;
    // The polygon in the local frame, for the ray test from the point (the origin there).
    std::vector<vec3> local;
    for (const point3& p : polygon) local.push_back(frame.toLocal(p));
    vec3 ln{glm::dot(normal, frame.u), glm::dot(normal, frame.v), glm::dot(normal, frame.n)};
    double cell = 2.0 / N, covered = 0;
    for (int i = 0; i < N; ++i)
        for (int j = 0; j < N; ++j) {
            double x = -1 + (i + 0.5) * cell, y = -1 + (j + 0.5) * cell;
            double r2 = x * x + y * y;
            if (r2 >= 1) continue;
            // Lift the cell centre to the hemisphere: that is the direction it stands for.
            vec3 d{x, y, std::sqrt(1 - r2)};
            if (glm::dot(ln, d) >= 0) continue; // parallel, or the back of the polygon
            if (rayHitsConvexPolygon(local, ln, {0, 0, 0}, d, 0,
                                     std::numeric_limits<double>::infinity()))
                covered += cell * cell;
        }
    return covered / pi;
}

} // namespace rad
