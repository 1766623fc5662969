#include "core/geometry/clip_homogeneous.h"

namespace rad {

namespace {

// The five planes as signed distances: kept where >= 0.
double distance(const glm::dvec4& c, int plane, double g) {
    switch (plane) {
    case 0:
        return g * c.w - c.x;
    case 1:
        return g * c.w + c.x;
    case 2:
        return g * c.w - c.y;
    case 3:
        return g * c.w + c.y;
    default:
        return c.z + c.w;
    }
}

constexpr int planeCount = 5;

} // namespace

bool insideGuard(const glm::dvec4& clip, double guard) {
    for (int p = 0; p < planeCount; ++p)
        if (distance(clip, p, guard) < 0) return false;
    return true;
}

bool insideGuard(const std::array<ClipCorner, 3>& triangle, double guard) {
    for (const ClipCorner& c : triangle)
        if (!insideGuard(c.clip, guard)) return false;
    return true;
}

std::vector<ClipCorner> clipToGuard(const std::array<ClipCorner, 3>& triangle, double guard) {
    std::vector<ClipCorner> polygon(triangle.begin(), triangle.end()), next;
    for (int p = 0; p < planeCount && !polygon.empty(); ++p) {
        next.clear();
        for (size_t k = 0; k < polygon.size(); ++k) {
            const ClipCorner& a = polygon[k];
            const ClipCorner& b = polygon[(k + 1) % polygon.size()];
            const double da = distance(a.clip, p, guard), db = distance(b.clip, p, guard);
            if (da >= 0) next.push_back(a);
            if ((da >= 0) != (db >= 0)) { // the edge crosses the plane: the corner on it
                const double t = da / (da - db);
                next.push_back({a.clip + t * (b.clip - a.clip), a.point + t * (b.point - a.point)});
            }
        }
        polygon.swap(next);
    }
    if (polygon.size() < 3) polygon.clear();
    return polygon;
}

} // namespace rad
