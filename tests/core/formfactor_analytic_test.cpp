// The closed forms of docs/ANALYTIC.md §1 against their tables, Lambert's formula against B-3, and
// the quadrature of Lambert's formula over a sending patch against C-11 and C-14.
#include "core/formfactors/formfactor_analytic.h"

#include "core/formfactors/lambert.h"
#include "core/scene/builtin_scenes.h"
#include "support/polygon.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rad;

namespace {
using radtest::polygon;
} // namespace

// The tables carry 7 to 10 significant digits: compare to half a unit of the last one.
TEST(ClosedForms, MatchTheTablesOfAnalyticMd) {
    EXPECT_NEAR(formFactorB3(1, 1, 1), 0.1385316060, 5e-11);
    EXPECT_NEAR(formFactorB3(2, 1, 1), 0.1673750, 5e-8);
    EXPECT_NEAR(formFactorB3(1, 1, 2), 0.0598641, 5e-8);
    EXPECT_NEAR(formFactorB3(0.5, 0.5, 1), 0.0598641, 5e-8);
    EXPECT_NEAR(formFactorC11(1, 1, 1), 0.1998248957, 5e-11);
    EXPECT_NEAR(formFactorC11(2, 1, 1), 0.2858754, 5e-8);
    EXPECT_NEAR(formFactorC11(1, 1, 0.5), 0.4152533, 5e-8);
    EXPECT_NEAR(formFactorC11(1, 1.5, 0.5), 0.4755764, 5e-8);
    EXPECT_NEAR(formFactorC11(1, 1, 2), 0.0685896, 5e-8);
    EXPECT_NEAR(formFactorC14(1, 1, 1), 0.2000437761, 5e-11);
    EXPECT_NEAR(formFactorC14(1, 2, 1), 0.1164263, 5e-8);
    EXPECT_NEAR(formFactorC14(1, 1, 2), 0.2328526, 5e-8);
    EXPECT_NEAR(formFactorC14(2, 1, 1), 0.2406360, 5e-8);
    EXPECT_NEAR(formFactorB12(1, 1), 0.5, 1e-15);
    EXPECT_NEAR(formFactorB12(0.5, 1), 0.2, 1e-15);
    EXPECT_NEAR(formFactorB13(1, 2, pi / 6), 0.1732051, 5e-8);
    EXPECT_NEAR(pointToDiskOffAxis(1, 1, 0.5), 0.4379826, 5e-8);
    EXPECT_NEAR(pointToDiskOffAxis(1, 1, 2), 0.0527864, 5e-8);
    EXPECT_NEAR(pointToDiskOffAxis(1, 1, 0), formFactorB12(1, 1), 1e-15);
    EXPECT_NEAR(formFactorCoaxialDisks(1, 1, 1), 0.3819660, 5e-8);
    EXPECT_NEAR(formFactorCoaxialDisks(0.5, 1, 1), 0.4688711, 5e-8);
    EXPECT_NEAR(formFactorCoaxialDisks(0.1, 0.2, 0.5), 0.1339313, 5e-8);
    // The unit cube closes: the opposite face and the four adjacent ones see everything.
    EXPECT_NEAR(formFactorC11(1, 1, 1) + 4 * formFactorC14(1, 1, 1), 1.0, 1e-14);
    // C-14 reciprocity: l w F12(l, w, h) = l h F12(l, h, w).
    EXPECT_NEAR(2 * formFactorC14(1, 2, 1), 1 * formFactorC14(1, 1, 2), 1e-14);
}

// Lambert's formula is exact, B-3 superposition too: they agree to rounding (1e-9 is generous).
TEST(ClosedForms, LambertEqualsB3SuperpositionAnywhereInThePlane) {
    struct Rect {
        double x0, x1, y0, y1, c;
    };
    for (Rect r : {Rect{0, 1, 0, 1, 1}, Rect{-0.5, 0.5, -0.5, 0.5, 1}, Rect{-2, 0.3, 0.1, 1.7, 0.8},
                   Rect{0.4, 3, -1, -0.2, 2.5}, Rect{113, 243, -223, -118, 548.8}}) {
        // The rectangle's front faces down, towards the point at the origin.
        std::vector<point3> rect = {
            {r.x0, r.y0, r.c}, {r.x0, r.y1, r.c}, {r.x1, r.y1, r.c}, {r.x1, r.y0, r.c}};
        EXPECT_NEAR(pointToPolygon({0, 0, 0}, {0, 0, 1}, rect),
                    pointToParallelRectangle(r.x0, r.x1, r.y0, r.y1, r.c), 1e-9);
    }
    // docs/ANALYTIC.md §1(a) and §4.2.
    EXPECT_NEAR(pointToParallelRectangle(-0.5, 0.5, -0.5, 0.5, 1), 0.2394564705, 1e-9);
    EXPECT_NEAR(pointToParallelRectangle(-1, 1, -1, 1, 1), 0.5541264240, 1e-9);
    EXPECT_NEAR(pointToParallelRectangle(113, 243, -223, -118, 548.8), 0.00992636, 5e-9);
}

TEST(GaussLegendre, IntegratesPolynomialsOfDegree2nMinus1Exactly) {
    for (int n : {1, 2, 3, 5, 8, 16}) {
        std::vector<double> x, w;
        gaussLegendre(n, x, w);
        for (int deg = 0; deg <= 2 * n - 1; ++deg) {
            double sum = 0;
            for (int k = 0; k < n; ++k) sum += w[size_t(k)] * std::pow(x[size_t(k)], deg);
            double exact = deg % 2 ? 0.0 : 2.0 / (deg + 1);
            EXPECT_NEAR(sum, exact, 1e-13) << "n=" << n << " degree " << deg;
        }
    }
}

// Quadrature of an exact, smooth (C-11) or edge-singular but integrable (C-14) integrand:
// 16 x 16 cells of 8 x 8 points is converged far below the 1e-6 the issue asks.
TEST(AreaToArea, QuadratureMatchesC11AndC14AndIsReciprocal) {
    Scene two = twoSquares();
    const Polygon& bottom = two.surfaces[0].polygons[0];
    const Polygon& top = two.surfaces[1].polygons[0];
    EXPECT_NEAR(areaToAreaUnoccluded(bottom, top), formFactorC11(1, 1, 1), 1e-6);
    EXPECT_NEAR(areaToAreaUnoccluded(top, bottom), formFactorC11(1, 1, 1), 1e-6);

    Scene perp = perpendicularSquares();
    const Polygon& floor = perp.surfaces[0].polygons[0];
    const Polygon& wall = perp.surfaces[1].polygons[0];
    EXPECT_NEAR(areaToAreaUnoccluded(floor, wall), formFactorC14(1, 1, 1), 1e-6);

    // Unequal rectangles sharing an edge of length 1: A1 = 1 x 2 (floor), A2 = 1 x 1 (wall).
    Polygon wide = polygon({{0, 0, 0}, {1, 0, 0}, {1, 2, 0}, {0, 2, 0}});
    Polygon wallUp = polygon({{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0}});
    double f12 = areaToAreaUnoccluded(wide, wallUp), f21 = areaToAreaUnoccluded(wallUp, wide);
    EXPECT_NEAR(f12, formFactorC14(1, 2, 1), 1e-6);
    EXPECT_NEAR(f21, formFactorC14(1, 1, 2), 1e-6);
    EXPECT_NEAR(wide.area * f12, wallUp.area * f21, 1e-6);

    // A triangle sender (the fan and collapsed-square path): two triangles make the square.
    Polygon t1 = polygon({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}),
            t2 = polygon({{0, 0, 0}, {1, 1, 0}, {0, 1, 0}});
    double viaTriangles = 0.5 * areaToAreaUnoccluded(t1, top) + 0.5 * areaToAreaUnoccluded(t2, top);
    EXPECT_NEAR(viaTriangles, formFactorC11(1, 1, 1), 1e-6);
}

// The analytic row at the patch centre is the exact point value (K = 1, the course's first
// approximation), and with K x K samples it tends to the area-to-area value.
TEST(AnalyticRowTest, CentreValueAndRefinementTowardsAreaToArea) {
    Scene two = twoSquares();
    std::vector<Polygon> receivers = {two.surfaces[0].polygons[0], two.surfaces[1].polygons[0]};
    AnalyticRow row(receivers);
    EXPECT_EQ(row.receiverCount(), 2u);
    EXPECT_STREQ(row.name(), "analytic");
    std::vector<double> f;
    row.computeRow({receivers[0], 1, {0}, {}}, f);
    ASSERT_EQ(f.size(), 2u);
    EXPECT_EQ(f[0], 0.0);
    EXPECT_NEAR(f[1], 4 * formFactorB3(0.5, 0.5, 1), 1e-12);
    // The midpoint rule on K x K cells: error ~ 1/K^2; at K = 32 well within 1e-4 of C-11.
    row.computeRow({receivers[0], 32, {0}, {}}, f);
    EXPECT_NEAR(f[1], formFactorC11(1, 1, 1), 1e-4);
    double coarse = std::abs(f[1] - formFactorC11(1, 1, 1));
    row.computeRow({receivers[0], 8, {0}, {}}, f);
    EXPECT_GT(std::abs(f[1] - formFactorC11(1, 1, 1)), coarse);
}

TEST(AnalyticRowTest, ClosedCubeRowsSumToOne) {
    // Every point inside a face of a closed cube sees the other five faces cover its whole
    // hemisphere, so each exact point row sums to 1 (up to rounding: 1e-12), for any K.
    Scene cube = furnaceCube();
    std::vector<Polygon> faces;
    for (auto& s : cube.surfaces) faces.push_back(s.polygons[0]);
    AnalyticRow row(faces);
    std::vector<double> f;
    for (int k : {1, 3}) {
        for (int i = 0; i < 6; ++i) {
            row.computeRow({faces[size_t(i)], k, {i}, {}}, f);
            double sum = 0;
            for (double x : f) sum += x;
            EXPECT_NEAR(sum, 1.0, 1e-12) << "face " << i << " K " << k;
        }
    }
}
