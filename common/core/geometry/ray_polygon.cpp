#include "core/geometry/ray_polygon.h"

namespace rad {

int firstHit(const std::vector<Polygon>& polygons, const point3& o, const vec3& d, double tMin,
             double& hitT, const std::vector<char>& ignore) {
    int best = -1;
    hitT = 1e300;
    for (size_t k = 0; k < polygons.size(); ++k) {
        if (!ignore.empty() && ignore[k]) continue;
        if (auto t = rayHitsConvexPolygon(polygons[k], o, d, tMin, hitT)) best = int(k), hitT = *t;
    }
    return best;
}

} // namespace rad
