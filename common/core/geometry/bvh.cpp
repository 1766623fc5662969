#include "core/geometry/bvh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace rad {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

struct Box {
    glm::vec3 lo{kInf, kInf, kInf}, hi{-kInf, -kInf, -kInf};
    void add(const glm::vec3& p) { lo = glm::min(lo, p), hi = glm::max(hi, p); }
    void add(const Box& b) { lo = glm::min(lo, b.lo), hi = glm::max(hi, b.hi); }
    // Half the surface area: the SAH only compares areas, so the factor 2 is left out.
    double halfArea() const {
        if (lo.x > hi.x) return 0; // empty
        const glm::dvec3 e = glm::dvec3(hi) - glm::dvec3(lo);
        return e.x * e.y + e.y * e.z + e.z * e.x;
    }
};

constexpr int kBins = 16;     // candidate split planes per axis: kBins - 1
constexpr int kMaxLeaf = 4;   // triangles a leaf may hold when the SAH prefers a split
constexpr int kSahDepth = 48; // past this depth, median splits (see BvhCaster::kMaxDepth)
// The cost of visiting a node's two children, in units of one triangle test.
constexpr double kTraversalCost = 1.0;

} // namespace

// The build, in its own struct so that it can fill BvhCaster's private arrays.
struct BvhBuilder {
    struct Item {
        Box box;
        glm::vec3 centre;
        uint32_t triangle; // index into `fan`
    };
    BvhCaster& out;
    std::vector<BvhCaster::Triangle> fan; // the triangles in the polygons' order
    std::vector<Item> items;

    // Builds the subtree over items[begin, end) and returns its node's index.
    uint32_t build(size_t begin, size_t end, int depth) {
        out.depth_ = std::max(out.depth_, depth + 1);
        Box box, centres;
        for (size_t i = begin; i < end; ++i) box.add(items[i].box), centres.add(items[i].centre);
        const uint32_t index = uint32_t(out.nodes_.size());
        out.nodes_.push_back(
            {{{box.lo.x, box.lo.y, box.lo.z}, {box.hi.x, box.hi.y, box.hi.z}}, 0, 0});
        const size_t n = end - begin;

        size_t mid = begin;
        if (n > 1)
            mid = depth < kSahDepth ? sahSplit(begin, end, box, centres)
                                    : median(begin, end, centres);
        if (mid == begin) { // a leaf
            BvhCaster::Node& node = out.nodes_[index];
            node.first = uint32_t(out.triangles_.size());
            node.count = uint32_t(n);
            for (size_t i = begin; i < end; ++i) out.triangles_.push_back(fan[items[i].triangle]);
            return index;
        }
        build(begin, mid, depth + 1); // lands at index + 1
        const uint32_t second = build(mid, end, depth + 1);
        out.nodes_[index].first = second;
        return index;
    }

    // The surface area heuristic: a ray that meets a box meets a child box with a probability
    // about the ratio of their surface areas, so splitting n triangles into (nL, nR) costs about
    //   kTraversalCost + (area(L) nL + area(R) nR) / area(parent)
    // triangle tests, against n for a leaf. The candidates are the planes between kBins slices of
    // the centres' extent on each axis; each triangle goes to the slice of its centre. Returns the
    // split point after partitioning items (the left part first), or `begin` for a leaf.
    size_t sahSplit(size_t begin, size_t end, const Box& box, const Box& centres) {
        const size_t n = end - begin;
        double best = std::numeric_limits<double>::infinity();
        int bestAxis = -1, bestBin = 0;
        for (int axis = 0; axis < 3; ++axis) {
            const double lo = centres.lo[axis], extent = double(centres.hi[axis]) - lo;
            if (!(extent > 0)) continue; // every centre in one plane: nothing to split on
            std::array<Box, kBins> bins;
            std::array<size_t, kBins> counts{};
            for (size_t i = begin; i < end; ++i) {
                const int b = binOf(items[i].centre[axis], lo, extent);
                bins[size_t(b)].add(items[i].box);
                ++counts[size_t(b)];
            }
            // Sweep from the right, keeping area x count of the right part for each plane ...
            std::array<double, kBins> rightCost{};
            Box right;
            size_t nRight = 0;
            for (int b = kBins - 1; b > 0; --b) {
                right.add(bins[size_t(b)]), nRight += counts[size_t(b)];
                rightCost[size_t(b)] = right.halfArea() * double(nRight);
            }
            // ... then from the left, adding the left part's: plane b lies before slice b.
            Box left;
            size_t nLeft = 0;
            for (int b = 1; b < kBins; ++b) {
                left.add(bins[size_t(b - 1)]), nLeft += counts[size_t(b - 1)];
                if (nLeft == 0 || nLeft == n) continue;
                const double cost = left.halfArea() * double(nLeft) + rightCost[size_t(b)];
                if (cost < best) best = cost, bestAxis = axis, bestBin = b;
            }
        }
        const double area = box.halfArea();
        if (bestAxis < 0) return n > size_t(kMaxLeaf) ? median(begin, end, centres) : begin;
        const double splitCost = kTraversalCost + (area > 0 ? best / area : double(n));
        if (n <= size_t(kMaxLeaf) && splitCost >= double(n)) return begin;
        const double lo = centres.lo[bestAxis], extent = double(centres.hi[bestAxis]) - lo;
        const auto mid = std::partition(
            items.begin() + std::ptrdiff_t(begin), items.begin() + std::ptrdiff_t(end),
            [&](const Item& it) { return binOf(it.centre[bestAxis], lo, extent) < bestBin; });
        return size_t(mid - items.begin());
    }

    static int binOf(float c, double lo, double extent) {
        const int b = int((double(c) - lo) / extent * kBins);
        return std::clamp(b, 0, kBins - 1);
    }

    // Half the triangles on each side, by their centres along the longest axis of the centres
    // (in any order when the centres coincide): the depth can only grow by log2 n from here.
    size_t median(size_t begin, size_t end, const Box& centres) {
        if (end - begin <= size_t(kMaxLeaf)) return begin;
        const glm::vec3 e = centres.hi - centres.lo;
        const int axis = e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
        const size_t mid = begin + (end - begin) / 2;
        std::nth_element(items.begin() + std::ptrdiff_t(begin), items.begin() + std::ptrdiff_t(mid),
                         items.begin() + std::ptrdiff_t(end), [axis](const Item& a, const Item& b) {
                             return a.centre[axis] < b.centre[axis];
                         });
        return mid;
    }
};

BvhCaster::BvhCaster(const std::vector<Polygon>& polygons) : polygons_(polygons.size()) {
    BvhBuilder b{*this, {}, {}};
    for (size_t p = 0; p < polygons.size(); ++p) {
        const auto& vs = polygons[p].vertices;
        for (size_t k = 1; k + 1 < vs.size(); ++k) { // a fan: the polygons are convex
            Triangle t{};
            BvhBuilder::Item item{};
            const point3* corners[3] = {&vs[0], &vs[k], &vs[k + 1]};
            for (int c = 0; c < 3; ++c) {
                const glm::vec3 x(*corners[c]); // rounded to float, as Embree stores it
                t.v[c][0] = x.x, t.v[c][1] = x.y, t.v[c][2] = x.z;
                item.box.add(x);
            }
            t.polygon = int(p);
            item.centre = 0.5f * (item.box.lo + item.box.hi);
            item.triangle = uint32_t(b.fan.size());
            b.fan.push_back(t);
            b.items.push_back(item);
        }
    }
    if (b.items.empty()) return; // no tree: every ray misses
    nodes_.reserve(2 * b.items.size());
    triangles_.reserve(b.items.size());
    b.build(0, b.items.size(), 0);
    nodes_.shrink_to_fit();
}

struct BvhCaster::Ray {
    glm::dvec3 o, d, inv; // inv = 1 / d per axis (infinite where d is 0)
    int far[3];           // per axis, the box corner the ray leaves by: 1 (high) when d_k >= 0
    int kx, ky, kz;       // the axes of the triangle test: kz where |d| is largest
    double sx, sy, sz;    // its shear: d_kx / d_kz, d_ky / d_kz, 1 / d_kz
    Ray(const point3& origin, const vec3& dir) : o(origin), d(dir), inv(1.0 / dir) {
        for (int k = 0; k < 3; ++k) far[k] = std::signbit(inv[k]) ? 0 : 1;
        const vec3 a = glm::abs(d);
        kz = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
        kx = (kz + 1) % 3, ky = (kz + 2) % 3;
        sx = d[kx] / d[kz], sy = d[ky] / d[kz], sz = 1 / d[kz];
    }
};

// The triangle test below relies on a x b - c x d being exactly the negative of c x d - a x b: no
// fused multiply-adds (GCC makes none in ISO C++ mode; clang would where the target has them).
#if defined(__clang__)
#pragma clang fp contract(off)
#endif

namespace {

// The two tests below run for every node and triangle a ray meets: inlined into the walk.
#if defined(__GNUC__) || defined(__clang__)
#define RAD_BVH_INLINE inline __attribute__((always_inline))
#else
#define RAD_BVH_INLINE inline
#endif

// The slab test. A box is where three slabs overlap, one per axis, each the space between two
// parallel planes. Along axis k the ray is inside its slab for t between (lo_k - o_k) / d_k and
// (hi_k - o_k) / d_k (the first is the entry when d_k > 0, the exit when d_k < 0). It meets the box
// when the latest of the three entries comes before the earliest exit, and that stretch overlaps
// (tMin, tMax). A ray parallel to a slab (d_k = 0) gives two infinities of one sign (outside: a
// miss) or of both (inside: no limit); a 0 x inf (its origin on a plane of the slab) is NaN, which
// the comparisons below pass over, so the box is kept: a wrong keep only costs time. The exit is
// pushed out by a few units of double rounding, so that a flat box (a wall in its plane) is
// never lost to rounding. `enter` gets the ray's entry into the box.
template <class Node, class Ray>
RAD_BVH_INLINE bool hitsBox(const Node& n, const Ray& r, double tMin, double tMax, double& enter) {
    double t0 = tMin, t1 = tMax;
    for (int k = 0; k < 3; ++k) {
        const int f = r.far[k]; // the sign of d_k says which plane comes first
        const double a = (double(n.corner[1 - f][k]) - r.o[k]) * r.inv[k];
        const double b = (double(n.corner[f][k]) - r.o[k]) * r.inv[k];
        if (a > t0) t0 = a;
        if (b < t1) t1 = b;
    }
    t1 += std::fabs(t1) * 4e-16; // -inf (a miss) becomes NaN, still a miss below
    enter = t0;
    return t0 <= t1;
}

// The triangle test, watertight (after Woop, Benthin and Wald, 2013). In a frame that moves the
// ray's origin to 0 and shears its direction onto the kz axis, the ray is the point (0, 0) of
// the (kx, ky) plane, and the triangle is its corners' images there. The ray meets the triangle
// when (0, 0) is on one side of all three edges: the edge functions U, V, W (twice the signed
// areas of the corners' pairs with the origin) are all >= 0 or all <= 0. A corner's image depends
// only on the corner and the ray, and an edge's function on its two corners' images, computed by
// one expression in either triangle that shares it (with its sign changed): so a ray through a
// shared edge meets at least one of the two triangles, never neither, as a plain barycentric test
// may in rounding. The edges are closed (0 is inside). U + V + W is 0 for a ray in the plane of
// the triangle (a miss); t comes from the corners' kz coordinates weighted by U, V, W.
template <class Triangle, class Ray>
RAD_BVH_INLINE bool hitsTriangle(const Triangle& tri, const Ray& r, double tMin, double tMax,
                                 double& t) {
    double x[3], y[3], z[3];
    for (int c = 0; c < 3; ++c) {
        const double ax = double(tri.v[c][r.kx]) - r.o[r.kx];
        const double ay = double(tri.v[c][r.ky]) - r.o[r.ky];
        const double az = double(tri.v[c][r.kz]) - r.o[r.kz];
        x[c] = ax - r.sx * az, y[c] = ay - r.sy * az, z[c] = r.sz * az;
    }
    const double u = x[2] * y[1] - y[2] * x[1];
    const double v = x[0] * y[2] - y[0] * x[2];
    const double w = x[1] * y[0] - y[1] * x[0];
    if ((u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0)) return false;
    const double det = u + v + w;
    if (det == 0) return false;
    t = (u * z[0] + v * z[1] + w * z[2]) / det;
    return t > tMin && t < tMax;
}

} // namespace

// The walk: from the root, test both children's boxes, go on into the nearer and keep the other
// on the stack with its entry t; a kept node whose entry lies beyond the nearest hit found since
// is dropped when it comes off the stack. AnyHit stops at the first hit (occluded).
template <bool AnyHit>
int BvhCaster::traverse(const Ray& ray, double tMin, double& tMax, int ignore, int ignore2) const {
    if (nodes_.empty()) return -1;
    struct Entry {
        uint32_t node;
        double enter;
    };
    Entry stack[kMaxDepth];
    int top = 0, found = -1;
    double enter;
    if (!hitsBox(nodes_[0], ray, tMin, tMax, enter)) return -1;
    uint32_t at = 0;
    for (;;) {
        const Node& node = nodes_[at];
        if (node.count > 0) {
            for (uint32_t i = node.first; i < node.first + node.count; ++i) {
                const Triangle& tri = triangles_[i];
                if (tri.polygon == ignore || tri.polygon == ignore2) continue;
                double t;
                if (!hitsTriangle(tri, ray, tMin, tMax, t)) continue;
                found = tri.polygon;
                if constexpr (AnyHit) return found;
                tMax = t; // the interval stays open: a tie at this t keeps the first polygon
            }
        } else {
            double enterA, enterB;
            const uint32_t a = at + 1, b = node.first;
            const bool hitA = hitsBox(nodes_[a], ray, tMin, tMax, enterA);
            const bool hitB = hitsBox(nodes_[b], ray, tMin, tMax, enterB);
            if (hitA && hitB) {
                const bool aFirst = enterA <= enterB;
                stack[top++] = aFirst ? Entry{b, enterB} : Entry{a, enterA};
                at = aFirst ? a : b;
                continue;
            }
            if (hitA || hitB) {
                at = hitA ? a : b;
                continue;
            }
        }
        // Next: the nearest kept node that the ray can still reach before tMax.
        for (;;) {
            if (top == 0) return found;
            const Entry e = stack[--top];
            if (e.enter <= tMax) {
                at = e.node;
                break;
            }
        }
    }
}

std::optional<RayHit> BvhCaster::intersect(const point3& o, const vec3& d, double tMin, double tMax,
                                           int ignore) const {
    const Ray ray(o, d);
    const int polygon = traverse<false>(ray, tMin, tMax, ignore, -1);
    if (polygon < 0) return std::nullopt;
    return RayHit{polygon, tMax};
}

bool BvhCaster::occluded(const point3& o, const vec3& d, double tMin, double tMax, int ignore,
                         int ignore2) const {
    const Ray ray(o, d);
    return traverse<true>(ray, tMin, tMax, ignore, ignore2) >= 0;
}

} // namespace rad
