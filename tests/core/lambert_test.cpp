// Lambert's contour formula against the closed forms of docs/ANALYTIC.md §1(a) and §1(e).
#include "core/formfactors/lambert.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace rad;

namespace {
// A polygon written with its back to the point (docs/ANALYTIC.md §1(e) lists it the other way
// round), reversed so that its front faces the point.
std::vector<point3> facing(std::vector<point3> v) {
    std::reverse(v.begin(), v.end());
    return v;
}
} // namespace

// Tolerance 1e-9: the formula is exact; the table's values carry 10 significant digits.
TEST(Lambert, MatchesB3AndTheAnalyticTable) {
    point3 o{0, 0, 0};
    EXPECT_NEAR(pointToPolygon(o, {0, 0, 1}, facing({{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}})),
                0.1385316060, 1e-9);
    EXPECT_NEAR(
        pointToPolygon(o, {0, 0, 1}, facing({{0.2, -0.3, 1.0}, {1.5, 0.4, 1.3}, {-0.4, 0.9, 0.8}})),
        0.1580665199, 1e-9);
    // 4·B3(0.5, 0.5, 1): unit square centred above the point.
    EXPECT_NEAR(pointToPolygon(o, {0, 0, 1},
                               {{-0.5, -0.5, 1}, {-0.5, 0.5, 1}, {0.5, 0.5, 1}, {0.5, -0.5, 1}}),
                0.2394564705, 1e-9);
    // Perpendicular wall in the plane y = 2, listed facing the point (table value: 6 digits).
    EXPECT_NEAR(
        pointToPolygon(o, {0, 0, 1}, {{-0.7, 2, 0}, {0.9, 2, 0}, {0.9, 2, 1.3}, {-0.7, 2, 1.3}}),
        0.0346487, 1e-7);
}

TEST(Lambert, BackFacingAndBehindGiveZeroAndClippingIsExact) {
    point3 o{0, 0, 0};
    // The same square seen from behind emits nothing towards the point.
    EXPECT_EQ(pointToPolygon(o, {0, 0, 1}, {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}), 0.0);
    // A square straddling the tangent plane: only its upper half counts, which is the
    // perpendicular rectangle x in [-0.5,0.5], z in [0,1] at y = 1.
    std::vector<point3> straddle = {{-0.5, 1, -1}, {0.5, 1, -1}, {0.5, 1, 1}, {-0.5, 1, 1}};
    std::vector<point3> upper = {{-0.5, 1, 0}, {0.5, 1, 0}, {0.5, 1, 1}, {-0.5, 1, 1}};
    EXPECT_NEAR(pointToPolygon(o, {0, 0, 1}, straddle), pointToPolygon(o, {0, 0, 1}, upper), 1e-15);
    EXPECT_GT(pointToPolygon(o, {0, 0, 1}, upper), 0.0);
}
