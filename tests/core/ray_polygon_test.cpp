// The library's one ray test against a convex polygon (core/geometry/ray_polygon.h): the plane's
// t, an open interval, closed edges, the edge slack, both sides hit, parallel rays miss.
#include "core/geometry/ray_polygon.h"

#include "support/polygon.h"

#include <gtest/gtest.h>

using namespace rad;
using radtest::polygon;

namespace {
// The unit square in the plane z = 1, facing down (-z), towards a ray from the origin going up.
Polygon square() {
    return polygon({{0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1}});
}
} // namespace

TEST(RayPolygon, HitsInsideAtThePlanesT) {
    auto t = rayHitsConvexPolygon(square(), {0.25, 0.5, 0}, {0, 0, 2}, 0, 10);
    ASSERT_TRUE(t.has_value());
    EXPECT_DOUBLE_EQ(*t, 0.5); // o + t d reaches z = 1 at t = 1/2
    // The back of the polygon is hit as well: both sides block.
    EXPECT_TRUE(rayHitsConvexPolygon(square(), {0.25, 0.5, 2}, {0, 0, -1}, 0, 10));
    EXPECT_FALSE(rayHitsConvexPolygon(square(), {1.25, 0.5, 0}, {0, 0, 1}, 0, 10)); // beside it
}

TEST(RayPolygon, TheIntervalIsOpen) {
    // The plane is met at t = 1: (0, 1) and (1, 2) both leave it out, (0, 1.5) holds it.
    EXPECT_FALSE(rayHitsConvexPolygon(square(), {0.5, 0.5, 0}, {0, 0, 1}, 0, 1));
    EXPECT_FALSE(rayHitsConvexPolygon(square(), {0.5, 0.5, 0}, {0, 0, 1}, 1, 2));
    EXPECT_TRUE(rayHitsConvexPolygon(square(), {0.5, 0.5, 0}, {0, 0, 1}, 0, 1.5));
    // Behind the origin: t = -1 is below any tMin >= 0.
    EXPECT_FALSE(rayHitsConvexPolygon(square(), {0.5, 0.5, 2}, {0, 0, 1}, 0, 10));
}

TEST(RayPolygon, EdgesAreClosedAndTheSlackWidensThem) {
    // x = 1 is an edge: on it counts as inside; 1e-3 beyond it only with a slack of 1e-2.
    EXPECT_TRUE(rayHitsConvexPolygon(square(), {1, 0.5, 0}, {0, 0, 1}, 0, 10));
    EXPECT_FALSE(rayHitsConvexPolygon(square(), {1.001, 0.5, 0}, {0, 0, 1}, 0, 10));
    EXPECT_TRUE(rayHitsConvexPolygon(square(), {1.001, 0.5, 0}, {0, 0, 1}, 0, 10, 1e-2));
    EXPECT_FALSE(rayHitsConvexPolygon(square(), {1.02, 0.5, 0}, {0, 0, 1}, 0, 10, 1e-2));
}

TEST(RayPolygon, ParallelRaysMiss) {
    EXPECT_FALSE(rayHitsConvexPolygon(square(), {0.5, 0.5, 1}, {1, 0, 0}, -10, 10));
}

TEST(RayPolygon, FirstHitIsTheNearestNotIgnored) {
    std::vector<Polygon> ps = {square(), polygon({{0, 0, 3}, {0, 1, 3}, {1, 1, 3}, {1, 0, 3}})};
    double t = 0;
    EXPECT_EQ(firstHit(ps, {0.5, 0.5, 0}, {0, 0, 1}, 0, t), 0);
    EXPECT_DOUBLE_EQ(t, 1);
    EXPECT_EQ(firstHit(ps, {0.5, 0.5, 0}, {0, 0, 1}, 0, t, {1, 0}), 1);
    EXPECT_DOUBLE_EQ(t, 3);
    EXPECT_EQ(firstHit(ps, {2, 0.5, 0}, {0, 0, 1}, 0, t), -1);
}
