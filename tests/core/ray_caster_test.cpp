// The Embree ray caster against the suite's own exact ray-polygon test
// (core/geometry/ray_polygon.h) run over every polygon: the same nearest polygon and the same t, on
// rays through the Cornell box.
#include "core/base/parallel_for.h"
#include "core/geometry/ray_caster.h"
#include "core/geometry/ray_polygon.h"
#include "core/scene/builtin_scenes.h"

#include <gtest/gtest.h>

#include <atomic>
#include <random>

using namespace rad;

namespace {
int bruteForce(const std::vector<Polygon>& polys, const point3& o, const vec3& d, double tMin,
               double& t, int ignore) {
    int best = -1;
    t = 1e300;
    for (size_t i = 0; i < polys.size(); ++i) {
        if (int(i) == ignore) continue;
        if (auto h = rayHitsConvexPolygon(polys[i], o, d, tMin, t)) t = *h, best = int(i);
    }
    return best;
}
} // namespace

TEST(RayCaster, NearestHitMatchesTheExactTestOnEveryPolygon) {
    const Scene scene = cornellBox();
    const ScenePolygons sp = scenePolygons(scene);
    const RayCaster caster(sp.polygons);
    ASSERT_EQ(caster.polygonCount(), sp.polygons.size());
    const double diag = scene.bounds().diagonal();
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    int agree = 0, rays = 20000, nearEdge = 0, hits = 0;
    for (int k = 0; k < rays; ++k) {
        // From a point on a random polygon (as the gather and the tracer cast), any direction
        // into its front half-space.
        const int from = int(u(rng) * double(sp.polygons.size())) % int(sp.polygons.size());
        const Polygon& p = sp.polygons[size_t(from)];
        const double a = u(rng), b = u(rng) * (1 - a);
        const point3 o = p.vertices[0] + a * (p.vertices[1] - p.vertices[0]) +
                         b * (p.vertices[2] - p.vertices[0]);
        vec3 d = glm::normalize(vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5));
        if (glm::dot(d, p.normal) < 0) d = -d;
        double tExact;
        const int exact = bruteForce(sp.polygons, o, d, 0, tExact, from);
        const auto hit = caster.intersect(o, d, 0, 1e30, from);
        if (exact < 0) {
            EXPECT_FALSE(hit.has_value());
            continue;
        }
        ASSERT_TRUE(hit.has_value()) << "ray " << k;
        ++hits;
        if (hit->polygon == exact) {
            ++agree;
            // Single precision: within 1e-5 of the box's size (about 0.01 mm of 1.1 m).
            EXPECT_NEAR(hit->t, tExact, 1e-5 * diag);
        } else {
            // Two polygons met at one t (a shared edge or a corner): both answers are right.
            ++nearEdge;
            EXPECT_NEAR(hit->t, tExact, 1e-5 * diag) << "ray " << k;
        }
        // Blocked just beyond the hit, free just before it (margins of single precision).
        const double margin = 2e-5 * diag;
        if (tExact > 2 * margin) {
            EXPECT_FALSE(caster.occluded(o, d, 0, tExact - margin, from)) << "ray " << k;
        }
        EXPECT_TRUE(caster.occluded(o, d, 0, tExact + margin, from)) << "ray " << k;
    }
    // The box is open at the front: about a fifth of the rays leave it. Ties at shared edges
    // are rare: a few in 20 000 rays.
    EXPECT_GT(hits, rays / 2);
    EXPECT_GT(agree, hits - 50);
    EXPECT_LT(nearEdge, 50);
}

TEST(RayCaster, SkipsTheIgnoredPolygonsAndIsSafeFromManyThreads) {
    // Two parallel squares, one in front of the other: the ray meets the nearer one unless it
    // is ignored.
    std::vector<Polygon> polys(2);
    for (int i = 0; i < 2; ++i) {
        const double z = 1 + i;
        polys[size_t(i)].vertices = {{-1, -1, z}, {1, -1, z}, {1, 1, z}, {-1, 1, z}};
        polys[size_t(i)].init();
    }
    const RayCaster caster(polys);
    std::atomic<int> wrong{0};
    parallelFor(10000, [&](size_t i) {
        const vec3 d(0.5 * (double(i % 100) / 100 - 0.5), 0.3, 1);
        const auto first = caster.intersect({0, 0, 0}, d, 0, 1e30);
        const auto second = caster.intersect({0, 0, 0}, d, 0, 1e30, 0);
        if (!first || first->polygon != 0 || std::abs(first->t - 1) > 1e-6) ++wrong;
        if (!second || second->polygon != 1 || std::abs(second->t - 2) > 1e-6) ++wrong;
        if (caster.occluded({0, 0, 0}, d, 0, 3, 0, 1)) ++wrong;
    });
    EXPECT_EQ(wrong.load(), 0);
    EXPECT_FALSE(caster.intersect({0, 0, 0}, {0, 0, -1}, 0, 1e30).has_value());
}
