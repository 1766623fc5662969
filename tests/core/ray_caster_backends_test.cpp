// The suite's own BVH (core/geometry/bvh.h) against a reference on every built-in scene and two
// larger ones: Embree (RayCaster) when the build has it, else the exact ray-polygon test
// (core/geometry/ray_polygon.h) looped over every polygon. Plus a few exact cases of the BVH
// alone on geometry whose answers are known.
#include "core/base/parallel_for.h"
#include "core/geometry/bvh.h"
#include "core/geometry/ray_caster.h"
#include "core/geometry/ray_polygon.h"
#include "core/scene/builtin_scenes.h"
#include "core/scene/large_scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>

using namespace rad;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Polygon square(double x0, double y0, double size, double z) {
    Polygon p;
    p.vertices = {{x0, y0, z}, {x0 + size, y0, z}, {x0 + size, y0 + size, z}, {x0, y0 + size, z}};
    p.init();
    return p;
}

// ---------------------------------------------------------------------------------------------
// Exact cases: a unit square at z = 1 (coordinates exact in float, so the BVH's answers are too).

TEST(BvhCaster, HitsAUnitSquareAtItsKnownT) {
    const BvhCaster bvh({square(0, 0, 1, 1)});
    EXPECT_EQ(bvh.polygonCount(), 1u);
    EXPECT_EQ(bvh.triangleCount(), 2u);
    const auto hit = bvh.intersect({0.25, 0.5, -1}, {0, 0, 1}, 0, kInf);
    ASSERT_TRUE(hit.has_value());
    EXPECT_EQ(hit->polygon, 0);
    EXPECT_DOUBLE_EQ(hit->t, 2); // from z = -1 to z = 1
    // d need not be unit: t scales with 1 / |d|.
    const auto half = bvh.intersect({0.25, 0.5, -1}, {0, 0, 4}, 0, kInf);
    ASSERT_TRUE(half.has_value());
    EXPECT_DOUBLE_EQ(half->t, 0.5);
    // Both sides hit: from above, looking down.
    const auto back = bvh.intersect({0.7, 0.2, 3}, {0, 0, -1}, 0, kInf);
    ASSERT_TRUE(back.has_value());
    EXPECT_DOUBLE_EQ(back->t, 2);
    // An oblique ray onto the fan's shared diagonal (x = y): the square is closed, so it hits.
    const auto diagonal = bvh.intersect({0, 0, 0}, {0.5, 0.5, 1}, 0, kInf);
    ASSERT_TRUE(diagonal.has_value());
    EXPECT_DOUBLE_EQ(diagonal->t, 1);
}

TEST(BvhCaster, MissesJustOutsideTheEdgeAndHitsJustInside) {
    const BvhCaster bvh({square(0, 0, 1, 1)});
    for (const double e : {1e-6, 1e-9}) {
        EXPECT_FALSE(bvh.intersect({1 + e, 0.5, 0}, {0, 0, 1}, 0, kInf)) << e;
        EXPECT_TRUE(bvh.intersect({1 - e, 0.5, 0}, {0, 0, 1}, 0, kInf)) << e;
        EXPECT_FALSE(bvh.intersect({0.5, -e, 0}, {0, 0, 1}, 0, kInf)) << e;
        EXPECT_TRUE(bvh.intersect({0.5, e, 0}, {0, 0, 1}, 0, kInf)) << e;
        EXPECT_FALSE(bvh.occluded({0.5, 1 + e, 0}, {0, 0, 1}, 0, kInf)) << e;
        EXPECT_TRUE(bvh.occluded({0.5, 1 - e, 0}, {0, 0, 1}, 0, kInf)) << e;
    }
    // On the edge itself: closed, a hit; and at a corner, where the ray's origin is on two of the
    // box's planes and parallel to them (0 x inf in the slab test).
    EXPECT_TRUE(bvh.intersect({1, 0.5, 0}, {0, 0, 1}, 0, kInf));
    EXPECT_TRUE(bvh.intersect({0, 0, 0}, {0, 0, 1}, 0, kInf));
    EXPECT_TRUE(bvh.intersect({1, 1, 0}, {0, 0, 1}, 0, kInf));
    // A ray in the square's plane misses (parallel), one beside it misses too.
    EXPECT_FALSE(bvh.intersect({-1, 0.5, 1}, {1, 0, 0}, 0, kInf));
    EXPECT_FALSE(bvh.intersect({-1, 0.5, 0}, {1, 0, 0}, 0, kInf));
}

TEST(BvhCaster, KeepsTheIntervalOpenAndHonoursIgnore) {
    // Squares at z = 1 and z = 2, one above the other.
    const BvhCaster bvh({square(0, 0, 1, 1), square(0, 0, 1, 2)});
    const point3 o(0.5, 0.5, 0);
    const vec3 d(0, 0, 1);
    EXPECT_FALSE(bvh.intersect(o, d, 0, 1)); // t = 1 is outside (0, 1)
    EXPECT_EQ(bvh.intersect(o, d, 0, 1.0000001)->polygon, 0);
    EXPECT_EQ(bvh.intersect(o, d, 1, kInf)->polygon, 1); // t = 1 is outside (1, inf)
    EXPECT_FALSE(bvh.occluded(o, d, 0, 1));
    EXPECT_TRUE(bvh.occluded(o, d, 0, 1.0000001));
    EXPECT_FALSE(bvh.occluded(o, d, 2, kInf));
    // ignore: the nearer square is skipped (occluded: either, or both).
    const auto second = bvh.intersect(o, d, 0, kInf, 0);
    ASSERT_TRUE(second.has_value());
    EXPECT_EQ(second->polygon, 1);
    EXPECT_DOUBLE_EQ(second->t, 2);
    EXPECT_TRUE(bvh.occluded(o, d, 0, kInf, 0));
    EXPECT_TRUE(bvh.occluded(o, d, 0, kInf, 1));
    EXPECT_FALSE(bvh.occluded(o, d, 0, kInf, 0, 1));
    EXPECT_FALSE(bvh.occluded(o, d, 0, kInf, 1, 0));
    // Nothing behind the origin, nothing in an empty caster.
    EXPECT_FALSE(bvh.intersect(o, -d, 0, kInf));
    const BvhCaster empty({});
    EXPECT_FALSE(empty.intersect(o, d, 0, kInf));
    EXPECT_FALSE(empty.occluded(o, d, 0, kInf));
}

TEST(BvhCaster, NoRayFallsBetweenTheTrianglesOfAFan) {
    // A tilted regular 12-gon, cut into a fan of 10 triangles, and rays from scattered origins
    // aimed at points of its inner diagonals (which two triangles share): the points are rounded
    // to double, so each lies a hair to one side of its diagonal, and a test that is not watertight
    // can miss both triangles there. Every ray must hit, at the t of the aimed point.
    Polygon p;
    for (int k = 0; k < 12; ++k) {
        const double a = 2 * pi * k / 12;
        const glm::vec3 x(0.3 + std::cos(a), 0.7 + std::sin(a), 0.1 * std::cos(a));
        p.vertices.push_back(point3(x)); // exact in float: the BVH's triangles are these
    }
    p.init();
    const BvhCaster bvh({p});
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0, 1);
    int missed = 0;
    for (int i = 0; i < 20000; ++i) {
        const size_t k = 2 + size_t(i % 9); // diagonals v0-v2 .. v0-v10
        const point3 target = p.vertices[0] + u(rng) * (p.vertices[k] - p.vertices[0]);
        const point3 o = point3(u(rng), u(rng), 1 + u(rng)) * 3.0 - vec3(1.5, 1.5, 0);
        const auto hit = bvh.intersect(o, target - o, 0, kInf);
        if (!hit || std::fabs(hit->t - 1) > 1e-6) ++missed;
    }
    EXPECT_EQ(missed, 0);
}

TEST(BvhCaster, FindsTheNearestOfManyAndStaysShallow) {
    // A 100 x 100 grid of small squares at heights that vary: the nearest along a vertical ray is
    // the one square under it, whichever way the tree was split.
    std::vector<Polygon> grid;
    for (int i = 0; i < 100; ++i)
        for (int j = 0; j < 100; ++j) grid.push_back(square(i, j, 0.5, 1 + (i * 7 + j * 3) % 11));
    const BvhCaster bvh(grid);
    EXPECT_LE(bvh.depth(), BvhCaster::kMaxDepth);
    EXPECT_LT(bvh.depth(), 40); // binned SAH on a uniform grid: about log2(20 000 / 4) + a few
    int wrong = 0;
    for (int i = 0; i < 100; ++i)
        for (int j = 0; j < 100; ++j) {
            const auto hit = bvh.intersect({i + 0.25, j + 0.25, -1}, {0, 0, 1}, 0, kInf);
            const double z = 1 + (i * 7 + j * 3) % 11;
            if (!hit || hit->polygon != i * 100 + j || std::fabs(hit->t - (z + 1)) > 1e-12 * z)
                ++wrong;
            if (bvh.intersect({i + 0.75, j + 0.25, -1}, {0, 0, 1}, 0, kInf)) ++wrong; // a gap
        }
    EXPECT_EQ(wrong, 0);
}

// ---------------------------------------------------------------------------------------------
// The comparison.

// The reference kernel: Embree through RayCaster when this build has it, else every polygon by
// the exact test (slow, but the scenes here have at most a few thousand polygons).
struct Reference {
    const std::vector<Polygon>& polys;
    std::optional<RayCaster> embree;

    explicit Reference(const std::vector<Polygon>& p, bool exactOnly = false) : polys(p) {
        if (!exactOnly && RayCaster::kernelName().starts_with("Embree")) embree.emplace(p);
    }
    std::optional<RayHit> intersect(const point3& o, const vec3& d, double tMin, double tMax,
                                    int ignore) const {
        if (embree) return embree->intersect(o, d, tMin, tMax, ignore);
        std::optional<RayHit> best;
        for (size_t i = 0; i < polys.size(); ++i) {
            if (int(i) == ignore) continue;
            if (auto t = rayHitsConvexPolygon(polys[i], o, d, tMin, tMax))
                tMax = *t, best = RayHit{int(i), *t};
        }
        return best;
    }
    bool occluded(const point3& o, const vec3& d, double tMin, double tMax, int i1, int i2) const {
        if (embree) return embree->occluded(o, d, tMin, tMax, i1, i2);
        for (size_t i = 0; i < polys.size(); ++i)
            if (int(i) != i1 && int(i) != i2 && rayHitsConvexPolygon(polys[i], o, d, tMin, tMax))
                return true;
        return false;
    }
};

double distanceToSegment(const point3& x, const point3& a, const point3& b) {
    const vec3 ab = b - a;
    const double s = std::clamp(glm::dot(x - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
    return glm::length(x - (a + s * ab));
}

// The distance from x (on or near the polygon's plane) to the polygon's boundary.
double distanceToBoundary(const Polygon& p, const point3& x) {
    double best = kInf;
    for (size_t e = 0; e < p.vertices.size(); ++e)
        best = std::min(
            best, distanceToSegment(x, p.vertices[e], p.vertices[(e + 1) % p.vertices.size()]));
    return best;
}

struct Query {
    point3 o;
    vec3 d;
    double tMin, tMax;
    int ignore, ignore2;
};

struct Tally {
    size_t rays = 0, hits = 0, ties = 0;
    size_t sameHits = 0, within1e6 = 0; // hits on one polygon; of them, t within relative 1e-6
    double maxRelative = 0;             // the largest |t_bvh - t_ref| / t_ref of those
    double maxNormal = 0; // the largest |t_bvh - t_ref| |d| |cos| / D: the gap across the surface
    double maxRelativeClear = 0; // maxRelative over the hits with |cos| >= 0.1 and t |d| >= D / 10
    size_t segments = 0, coplanarEnds = 0, segmentTies = 0, coplanarTies = 0;
};

// Tolerances, for a scene of diagonal D. Both kernels round the vertices to float, Embree the
// ray's origin and direction as well: a hit point moves across its surface by about 2^-24 of the
// coordinates (6e-8 D or less in these scenes), and so along the ray by that over |cos|, the
// cosine between the ray and the surface's normal: a ray grazing a wall at cos = 0.01 may see its
// t differ by 6e-6 D / |d|. Hence
//  - the same t: within 1e-6 of t, or within 1e-6 D across the surface (|dt| |d| |cos|), ten
//    times the rounding;
//  - near an edge: a hit point within 1e-6 D of its polygon's boundary, over ten times the
//    rounding of the vertices, so a ray through it may fairly hit or miss in either kernel.
struct Tolerance {
    double diag;
    bool sameT(double a, double b, const vec3& d, double cosine) const {
        const double gap = std::fabs(a - b);
        return gap <= 1e-6 * std::max(a, b) || gap * glm::length(d) * cosine <= 1e-6 * diag;
    }
    double edge() const { return 1e-6 * diag; }
};

double cosine(const Polygon& p, const vec3& d) {
    return std::fabs(glm::dot(p.normal, d)) / glm::length(d);
}

// A disagreement between the BVH's answer and the reference's on one ray is a tie when each
// answer is sound on its own terms: a named polygon really lies on the ray at that t (the exact
// test, with the edges moved out by the edge tolerance), and either both t agree (two polygons
// at one t: a shared edge or corner) or the nearer hit lies within the edge tolerance of its
// polygon's boundary (the other kernel may fairly have passed it by).
bool isTie(const std::vector<Polygon>& polys, const Tolerance& tol, const Query& q,
           const std::optional<RayHit>& a, const std::optional<RayHit>& b) {
    auto sound = [&](const std::optional<RayHit>& h) {
        if (!h) return true;
        const Polygon& p = polys[size_t(h->polygon)];
        const auto t = rayHitsConvexPolygon(p, q.o, q.d, -kInf, kInf, tol.edge());
        return t && tol.sameT(*t, h->t, q.d, cosine(p, q.d));
    };
    auto nearEdge = [&](const std::optional<RayHit>& h) {
        return h && distanceToBoundary(polys[size_t(h->polygon)], q.o + h->t * q.d) <= tol.edge();
    };
    if (!sound(a) || !sound(b)) return false;
    if (a && b &&
        tol.sameT(a->t, b->t, q.d,
                  std::min(cosine(polys[size_t(a->polygon)], q.d),
                           cosine(polys[size_t(b->polygon)], q.d))))
        return true;
    const auto& nearer = !b || (a && a->t < b->t) ? a : b;
    return nearEdge(nearer);
}

// Whether the segment's two end polygons lie in one plane: the segment then runs inside that
// plane, and any other polygon of it that the segment crosses is met at a cosine of 0, where
// neither kernel's verdict means anything.
bool coplanarEnds(const std::vector<Polygon>& polys, const Tolerance& tol, const Query& q) {
    if (q.ignore < 0 || q.ignore2 < 0) return false;
    const Polygon &a = polys[size_t(q.ignore)], &b = polys[size_t(q.ignore2)];
    return std::fabs(glm::dot(a.normal, b.vertices[0] - a.vertices[0])) <= tol.edge() &&
           1 - std::fabs(glm::dot(a.normal, b.normal)) <= 1e-12;
}

// A segment's verdicts differ, not in a plane: a tie when something the exact test finds on it
// (within the tolerances) lies at one of its ends or near an edge of that polygon.
bool isSegmentTie(const std::vector<Polygon>& polys, const Tolerance& tol, const Query& q) {
    for (size_t i = 0; i < polys.size(); ++i) {
        if (int(i) == q.ignore || int(i) == q.ignore2) continue;
        const auto t = rayHitsConvexPolygon(polys[i], q.o, q.d, -kInf, kInf, tol.edge());
        if (!t) continue;
        const double c = cosine(polys[i], q.d);
        const bool atEnd = tol.sameT(*t, q.tMin, q.d, c) || tol.sameT(*t, q.tMax, q.d, c);
        const bool inside = *t > q.tMin && *t < q.tMax;
        if (atEnd || (inside && distanceToBoundary(polys[i], q.o + *t * q.d) <= tol.edge()))
            return true;
    }
    return false;
}

vec3 randomDirection(std::mt19937_64& rng) {
    std::normal_distribution<double> g;
    for (;;) {
        const vec3 v(g(rng), g(rng), g(rng));
        if (glm::length(v) > 1e-3) return glm::normalize(v);
    }
}

point3 randomPointOn(const Polygon& p, std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(0, 1);
    const size_t k = 1 + size_t(rng() % (p.vertices.size() - 2)); // a triangle of the fan
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    return p.vertices[0] + a * (p.vertices[k] - p.vertices[0]) +
           b * (p.vertices[k + 1] - p.vertices[0]);
}

// `rays` nearest-hit queries (half from points in and around the scene's box, a quarter of them
// with a finite tMax; half from points on its polygons, which they ignore) and rays / 2 segments
// (between points on two polygons, both ignored, or two points of the box).
Tally compare(const std::string& name, const Scene& scene, size_t rays, uint64_t seed) {
    const ScenePolygons sp = scenePolygons(scene);
    const auto& polys = sp.polygons;
    const BvhCaster bvh(polys);
    const Reference ref(polys);
    const Bounds box = scene.bounds();
    const Tolerance tol{box.diagonal()};
    const vec3 margin = 0.1 * (box.hi - box.lo);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    auto inBox = [&] {
        const vec3 s(u(rng), u(rng), u(rng));
        return box.lo - margin + s * (box.hi - box.lo + 2.0 * margin);
    };
    auto onPolygon = [&](int& which) {
        which = int(rng() % polys.size());
        return randomPointOn(polys[size_t(which)], rng);
    };

    std::vector<Query> queries(rays), segments(rays / 2);
    for (size_t i = 0; i < rays; ++i) {
        Query& q = queries[i];
        q.ignore = q.ignore2 = -1;
        q.tMin = 0, q.tMax = kInf;
        if (i % 2 == 0) {
            q.o = inBox();
            if (i % 8 == 0) q.tMax = u(rng) * tol.diag;
        } else {
            q.o = onPolygon(q.ignore);
        }
        q.d = randomDirection(rng) * (0.5 + 1.5 * u(rng)); // not unit: t scales with it
    }
    for (size_t i = 0; i < segments.size(); ++i) {
        Query& q = segments[i];
        q.ignore = q.ignore2 = -1;
        point3 b;
        if (i % 2 == 0) {
            q.o = onPolygon(q.ignore), b = onPolygon(q.ignore2);
        } else {
            q.o = inBox(), b = inBox();
        }
        q.d = b - q.o, q.tMin = 0, q.tMax = 1;
    }

    // Both kernels, from every core: also a check that their queries are safe side by side.
    std::vector<std::optional<RayHit>> mine(rays), theirs(rays);
    parallelFor(rays, [&](size_t i) {
        const Query& q = queries[i];
        mine[i] = bvh.intersect(q.o, q.d, q.tMin, q.tMax, q.ignore);
        theirs[i] = ref.intersect(q.o, q.d, q.tMin, q.tMax, q.ignore);
    });
    std::vector<char> blockedMine(segments.size()), blockedTheirs(segments.size());
    parallelFor(segments.size(), [&](size_t i) {
        const Query& q = segments[i];
        blockedMine[i] = bvh.occluded(q.o, q.d, q.tMin, q.tMax, q.ignore, q.ignore2);
        blockedTheirs[i] = ref.occluded(q.o, q.d, q.tMin, q.tMax, q.ignore, q.ignore2);
    });

    Tally tally;
    tally.rays = rays, tally.segments = segments.size();
    int reported = 0;
    for (size_t i = 0; i < rays; ++i) {
        const auto &a = mine[i], &b = theirs[i];
        const Query& q = queries[i];
        if (a) ++tally.hits;
        if (!a && !b) continue;
        if (a && b && a->polygon == b->polygon) {
            const double c = cosine(polys[size_t(a->polygon)], q.d);
            if (tol.sameT(a->t, b->t, q.d, c)) {
                const double gap = std::fabs(a->t - b->t);
                ++tally.sameHits;
                if (gap <= 1e-6 * b->t) ++tally.within1e6;
                tally.maxRelative = std::max(tally.maxRelative, gap / b->t);
                if (c >= 0.1 && b->t * glm::length(q.d) >= 0.1 * tol.diag)
                    tally.maxRelativeClear = std::max(tally.maxRelativeClear, gap / b->t);
                tally.maxNormal = std::max(tally.maxNormal, gap * glm::length(q.d) * c / tol.diag);
                continue;
            }
        }
        if (isTie(polys, tol, q, a, b)) {
            ++tally.ties;
            continue;
        }
        ADD_FAILURE() << name << " ray " << i << ": BVH " << (a ? a->polygon : -1) << " at "
                      << (a ? a->t : 0) << ", reference " << (b ? b->polygon : -1) << " at "
                      << (b ? b->t : 0);
        if (++reported > 10) break;
    }
    for (size_t i = 0; i < segments.size(); ++i) {
        const bool planar = coplanarEnds(polys, tol, segments[i]);
        if (planar) ++tally.coplanarEnds;
        if (blockedMine[i] == blockedTheirs[i]) continue;
        if (planar) {
            ++tally.coplanarTies;
            continue;
        }
        if (isSegmentTie(polys, tol, segments[i])) {
            ++tally.segmentTies;
            continue;
        }
        ADD_FAILURE() << name << " segment " << i << ": BVH " << int(blockedMine[i])
                      << ", reference " << int(blockedTheirs[i]);
        if (++reported > 20) break;
    }
    std::cout << name << " (" << polys.size() << " polygons, " << bvh.triangleCount()
              << " triangles, depth " << bvh.depth() << ") against "
              << (ref.embree ? RayCaster::kernelName() : "every polygon") << ": " << tally.rays
              << " rays, " << tally.hits << " hits, " << tally.ties << " ties, " << tally.within1e6
              << " of " << tally.sameHits << " same-polygon hits within 1e-6 (max relative "
              << tally.maxRelative << ", clear of grazing " << tally.maxRelativeClear
              << ", max across the surface " << tally.maxNormal << " D); " << tally.segments
              << " segments, " << tally.segmentTies << " ties, " << tally.coplanarTies << " of "
              << tally.coplanarEnds << " in a plane differ\n";
    return tally;
}

} // namespace

// 100 000 rays and 50 000 segments a scene, ten scenes: 10^6 nearest-hit queries in all.
TEST(RayCasterBackends, BvhAgreesWithTheReferenceOnEveryScene) {
    std::vector<std::pair<std::string, Scene>> scenes;
    for (const BuiltinScene& b : builtinScenes()) scenes.emplace_back(b.name, b.make());
    scenes.emplace_back("cathedral:24", cathedral(24));
    scenes.emplace_back("factory:8", factory(8));
    const size_t perScene = 100000;
    Tally all;
    uint64_t seed = 1;
    for (const auto& [name, scene] : scenes) {
        const Tally t = compare(name, scene, perScene, seed++);
        all.rays += t.rays, all.hits += t.hits, all.ties += t.ties;
        all.sameHits += t.sameHits, all.within1e6 += t.within1e6;
        all.maxRelative = std::max(all.maxRelative, t.maxRelative);
        all.maxNormal = std::max(all.maxNormal, t.maxNormal);
        all.maxRelativeClear = std::max(all.maxRelativeClear, t.maxRelativeClear);
        all.segments += t.segments, all.segmentTies += t.segmentTies;
        all.coplanarEnds += t.coplanarEnds, all.coplanarTies += t.coplanarTies;
        // Every scene meets rays enough to mean something: a tenth of them at least (the two
        // squares fill little of the sphere of directions; in the rooms most rays hit).
        EXPECT_GT(t.hits, perScene / 10) << name;
    }
    EXPECT_EQ(all.rays, 1000000u);
    // Ties need a hit point within 1e-6 D of an edge, or two polygons at one t: a ray crosses
    // such a strip with a probability about (edge length x 2e-6 D) / area per polygon it meets,
    // of the order of 1e-5 in these scenes of polygons D / 10 to D / 1000 across. 1e-4 of the
    // rays, ten times that, would mean a kernel misses what it should not.
    EXPECT_LT(all.ties, all.rays / 10000);
    EXPECT_LT(all.segmentTies, all.segments / 10000);
    // Segments whose ends lie in one plane are left out (coplanarEnds): under a fifth of them,
    // most in the scenes of two squares, where half the pairs of ends are on one square.
    EXPECT_LT(all.coplanarEnds, all.segments / 5);
    // The same polygon: the t within 1e-6 D across the surface always (Tolerance), within relative
    // 1e-6 for most hits, and for every hit clear of grazing (|cos| >= 0.1, t |d| >= D / 10) within
    // relative 2^-24 L / (0.1 x 0.1 D) = 6e-6 (coordinates L up to D): the rounding to float of
    // Embree's origin, not the BVH's arithmetic, which the test below checks alone.
    EXPECT_GT(all.within1e6, all.sameHits * 8 / 10);
    EXPECT_LT(all.maxRelativeClear, 1e-5);
    std::cout << "in all: " << all.rays << " rays, " << all.ties << " ties, " << all.within1e6
              << " of " << all.sameHits << " same-polygon hits within relative 1e-6, max relative "
              << all.maxRelative << " (clear of grazing " << all.maxRelativeClear
              << "), across the surface " << all.maxNormal << " D; " << all.segments
              << " segments, " << all.segmentTies << " ties, " << all.coplanarTies << " of "
              << all.coplanarEnds << " in a plane differ\n";
}

// Where the coordinates are exact in float (the unit cubes and squares), the BVH's triangles are
// the polygons themselves, and its double arithmetic should give the exact test's t to a few
// units of double rounding over |cos|: within relative 1e-9 for any ray not closer than 1e-6 to
// parallel, and the same polygon but at edges and corners (a random ray meets none exactly).
TEST(RayCasterBackends, BvhMatchesTheExactTestInDoubleWhereFloatIsExact) {
    for (const char* name : {"furnace", "cube", "two-squares", "perpendicular-squares"}) {
        const Scene scene = findBuiltinScene(name)->make();
        const ScenePolygons sp = scenePolygons(scene);
        const BvhCaster bvh(sp.polygons);
        const Reference exact(sp.polygons, true);
        const Bounds box = scene.bounds();
        std::mt19937_64 rng(99);
        std::uniform_real_distribution<double> u(-0.5, 1.5);
        int wrong = 0, hits = 0;
        double worst = 0;
        for (int k = 0; k < 100000; ++k) {
            const point3 o = box.lo + vec3(u(rng), u(rng), u(rng)) * (box.hi - box.lo);
            const vec3 d = randomDirection(rng);
            const auto a = bvh.intersect(o, d, 0, kInf), b = exact.intersect(o, d, 0, kInf, -1);
            if (bool(a) != bool(b) || (a && a->polygon != b->polygon)) {
                ++wrong;
                continue;
            }
            if (!a || cosine(sp.polygons[size_t(a->polygon)], d) < 1e-6) continue;
            ++hits;
            worst = std::max(worst, std::fabs(a->t - b->t) / b->t);
        }
        EXPECT_EQ(wrong, 0) << name;
        EXPECT_LT(worst, 1e-9) << name;
        EXPECT_GT(hits, 10000) << name;
        std::cout << name << ": " << hits << " hits, max relative t difference " << worst << "\n";
    }
}
