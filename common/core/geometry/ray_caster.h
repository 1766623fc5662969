// Ray casting for whole scenes: the nearest polygon a ray meets, or whether a segment is blocked,
// through Embree (the field's standard kernel: a bounding-volume hierarchy over the triangles of
// the polygons, built once, traversed with SIMD). One caster serves every ray-based pass of the
// suite: the final gather, the visibility of hierarchical links, the Monte-Carlo form factors and
// the ray tracer of the two-pass method. Queries are const and safe from many threads at once.
// The kernel is chosen when the suite is configured (RAD_RAY_BACKEND): Embree, or the suite's
// own scalar BVH (core/geometry/bvh.h, ray_caster_bvh.cpp), the only one for WebAssembly; both
// keep the rules below (docs/DESIGN.md, "Ray casting backends").
//
// Rules (the same as core/geometry/ray_polygon.h, with one addition for single precision):
//  - the interval of t is open, (tMin, tMax), for the ray o + t d (d need not be unit);
//  - the triangles are in float (in both kernels; Embree rounds the ray too): a ray leaving a
//    polygon should pass that polygon as `ignore` rather than rely on tMin alone (a grazing ray
//    can meet its own plane again at a t far from 0);
//  - both sides of a polygon are hit; the caller decides what a back face means;
//  - each coordinate of o and d is finite and within 1.844e18 (Embree's FLT_LARGE), tMin and
//    tMax are not NaN (`traceable`): a query breaking it is a bug of its caller (a NaN normal),
//    stopped by RAD_CHECK with this rule's name rather than deep in the kernel.
#pragma once

#include "core/geometry/polygon.h"

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rad {

struct Scene;

struct RayHit {
    int polygon = -1; // index into the caster's polygon list
    double t = 0;     // o + t d is the hit point
};

class RayCaster {
  public:
    // The polygons (convex, with their derived normals) are copied into the kernel as triangle
    // fans; hits report the index in this list.
    explicit RayCaster(const std::vector<Polygon>& polygons);
    ~RayCaster();
    RayCaster(RayCaster&&) noexcept;
    RayCaster& operator=(RayCaster&&) noexcept;

    // The nearest polygon met by o + t d with tMin < t < tMax, skipping polygon `ignore` (-1:
    // none).
    std::optional<RayHit> intersect(const point3& o, const vec3& d, double tMin, double tMax,
                                    int ignore = -1) const;
    // Whether anything lies on o + t d for tMin < t < tMax (skipping `ignore` and `ignore2`):
    // the visibility term H of the course, one ray at a time.
    bool occluded(const point3& o, const vec3& d, double tMin, double tMax, int ignore = -1,
                  int ignore2 = -1) const;

    // The rule above on a query's ray.
    static bool traceable(const point3& o, const vec3& d, double tMin, double tMax) {
        constexpr double large = 1.844e18;
        for (int i = 0; i < 3; ++i)
            if (!(std::fabs(o[i]) <= large && std::fabs(d[i]) <= large)) return false;
        return !std::isnan(tMin) && !std::isnan(tMax);
    }

    size_t polygonCount() const;
    size_t triangleCount() const;
    // "Embree 3.13.5" or "BVH (suite's own, ...)", for the statistics and the benchmarks.
    static std::string kernelName();

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Every polygon of a scene in one list, with the surface and polygon it came from: what a
// RayCaster is built over when the caller thinks in surfaces.
struct ScenePolygons {
    std::vector<Polygon> polygons;
    std::vector<int> surface;      // per polygon: index into Scene::surfaces
    std::vector<int> localPolygon; // per polygon: index into that surface's polygons
};
ScenePolygons scenePolygons(const Scene& scene);

} // namespace rad
