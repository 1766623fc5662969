// The suite's own ray-casting kernel: a bounding-volume hierarchy (BVH) over the triangle fans of
// convex polygons, in portable scalar C++ (no SIMD intrinsics, no threads), so that it builds
// wherever a C++20 compiler does, WebAssembly included. It answers the same two queries as
// RayCaster (core/geometry/ray_caster.h) under the same rules, and RayCaster uses it in place of
// Embree when the build says RAD_RAY_BACKEND=bvh (docs/DESIGN.md, "Ray casting backends"). It is
// compiled into every build so that the tests and the benchmarks can set the two side by side.
//
// How it works, in three steps a student can follow in bvh.cpp:
//  1. each polygon becomes a fan of triangles, its vertices rounded to float like Embree's;
//  2. the triangles are sorted into a binary tree of boxes, each split chosen by the surface area
//     heuristic over a few bins of the triangles' centres, and the tree is laid out flat in one
//     array (a node's first child follows it, the second is named by index);
//  3. a query walks the tree with a small stack, nearer child first, skipping every box the ray
//     misses or reaches only beyond the nearest hit found so far.
//
// Rules (those of RayCaster): the interval of t is open, (tMin, tMax), for o + t d (d need not be
// unit); both sides of a triangle are hit; a triangle is closed (a ray through an edge hits it);
// polygons `ignore` and `ignore2` are skipped. Queries are const: safe from many threads at once.
#pragma once

#include "core/geometry/polygon.h"
#include "core/geometry/ray_caster.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace rad {

class BvhCaster {
  public:
    explicit BvhCaster(const std::vector<Polygon>& polygons);

    // The nearest polygon met by o + t d with tMin < t < tMax, skipping polygon `ignore` (-1:
    // none).
    std::optional<RayHit> intersect(const point3& o, const vec3& d, double tMin, double tMax,
                                    int ignore = -1) const;
    // Whether anything lies on o + t d for tMin < t < tMax, skipping `ignore` and `ignore2`.
    bool occluded(const point3& o, const vec3& d, double tMin, double tMax, int ignore = -1,
                  int ignore2 = -1) const;

    size_t polygonCount() const { return polygons_; }
    size_t triangleCount() const { return triangles_.size(); }
    size_t nodeCount() const { return nodes_.size(); }
    int depth() const { return depth_; } // the longest path from the root, in nodes

    // Deepest tree the build makes: past this depth it splits at the median, which halves the
    // triangles, so any count below 2^32 fits the traversal's stack of kMaxDepth entries.
    static constexpr int kMaxDepth = 80;

  private:
    // A node: its box (corner[0] the low one, corner[1] the high), and either its triangles (a
    // leaf: count > 0, triangles first .. first + count - 1) or its children (count == 0: this
    // node + 1, and node `first`). 32 bytes.
    struct Node {
        float corner[2][3];
        uint32_t first;
        uint32_t count;
    };
    // A triangle of a polygon's fan, its corners in float (their differences are exact in the
    // double arithmetic of the hit test). 40 bytes.
    struct Triangle {
        float v[3][3];
        int polygon;
    };
    struct Ray; // the query's ray with its reciprocal direction (bvh.cpp)

    template <bool AnyHit>
    int traverse(const Ray& ray, double tMin, double& tMax, int ignore, int ignore2) const;

    std::vector<Node> nodes_;
    std::vector<Triangle> triangles_; // in the order of the leaves
    size_t polygons_ = 0;
    int depth_ = 0;

    friend struct BvhBuilder;
};

} // namespace rad
