// RayCaster through the suite's own BVH (core/geometry/bvh.h): the backend of the builds without
// Embree (RAD_RAY_BACKEND=bvh, and always for WebAssembly). ray_caster.cpp is the Embree one;
// common/CMakeLists.txt compiles exactly one of the two.
#include "core/base/check.h"
#include "core/geometry/bvh.h"
#include "core/geometry/ray_caster.h"

namespace rad {

struct RayCaster::Impl {
    BvhCaster bvh;
};

RayCaster::RayCaster(const std::vector<Polygon>& polygons)
    : impl_(std::make_unique<Impl>(Impl{BvhCaster(polygons)})) {}

RayCaster::~RayCaster() = default;
RayCaster::RayCaster(RayCaster&&) noexcept = default;
RayCaster& RayCaster::operator=(RayCaster&&) noexcept = default;

std::optional<RayHit> RayCaster::intersect(const point3& o, const vec3& d, double tMin, double tMax,
                                           int ignore) const {
    RAD_CHECK(traceable(o, d, tMin, tMax),
              "a ray of finite origin and direction within 1.844e18 (RayCaster's rules)");
    return impl_->bvh.intersect(o, d, tMin, tMax, ignore);
}

bool RayCaster::occluded(const point3& o, const vec3& d, double tMin, double tMax, int ignore,
                         int ignore2) const {
    RAD_CHECK(traceable(o, d, tMin, tMax),
              "a ray of finite origin and direction within 1.844e18 (RayCaster's rules)");
    return impl_->bvh.occluded(o, d, tMin, tMax, ignore, ignore2);
}

size_t RayCaster::polygonCount() const {
    return impl_->bvh.polygonCount();
}
size_t RayCaster::triangleCount() const {
    return impl_->bvh.triangleCount();
}

std::string RayCaster::kernelName() {
    return "BVH (suite's own, binned SAH, scalar)";
}

} // namespace rad
