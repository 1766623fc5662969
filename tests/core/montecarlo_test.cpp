// The Monte-Carlo reference with occlusion against the closed forms (within 3 standard
// errors: a correct estimator fails that about 3 times in 1000, and the seeds are fixed, so a
// pass is reproducible), its closure in a box, occlusion, and reproducibility.
#include "core/formfactors/montecarlo.h"

#include "core/base/error.h"
#include "core/formfactors/formfactor_analytic.h"
#include "core/formfactors/lambert.h"
#include "core/scene/builtin_scenes.h"
#include "support/polygon.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace rad;

namespace {
using radtest::polygon;
std::vector<Polygon> polygonsOf(const Scene& s) {
    std::vector<Polygon> out;
    for (auto& surf : s.surfaces)
        for (auto& p : surf.polygons) out.push_back(p);
    return out;
}
} // namespace

TEST(MonteCarlo, MatchesC11AndC14WithinThreeStandardErrors) {
    MonteCarloOptions o;
    o.rays = 400000;
    o.seed = 11;
    auto two = polygonsOf(twoSquares());
    MonteCarloEstimate e = monteCarloAreaToArea(two[0], 0, 1, two, o);
    EXPECT_NEAR(e.value, formFactorC11(1, 1, 1), 3 * e.standardError);
    EXPECT_NEAR(e.standardError, std::sqrt(0.2 * 0.8 / o.rays), 1e-5); // Bernoulli trials
    EXPECT_EQ(e.rays, o.rays);

    auto perp = polygonsOf(perpendicularSquares());
    e = monteCarloAreaToArea(perp[0], 0, 1, perp, o);
    EXPECT_NEAR(e.value, formFactorC14(1, 1, 1), 3 * e.standardError);

    // Unequal rectangles: C-14 with w = 2, h = 1, and the other way round (reciprocity).
    std::vector<Polygon> pair = {polygon({{0, 0, 0}, {1, 0, 0}, {1, 2, 0}, {0, 2, 0}}),
                                 polygon({{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0}})};
    MonteCarloEstimate f12 = monteCarloAreaToArea(pair[0], 0, 1, pair, o);
    MonteCarloEstimate f21 = monteCarloAreaToArea(pair[1], 1, 0, pair, o);
    EXPECT_NEAR(f12.value, formFactorC14(1, 2, 1), 3 * f12.standardError);
    EXPECT_NEAR(f21.value, formFactorC14(1, 1, 2), 3 * f21.standardError);
    EXPECT_NEAR(2 * f12.value, 1 * f21.value,
                3 * std::hypot(2 * f12.standardError, f21.standardError));
}

TEST(MonteCarlo, PointToAreaMatchesLambertAndSeesOcclusion) {
    // From the centre of the bottom unit square to the top one a unit above: Lambert's contour
    // formula is exact without occlusion; within 3 standard errors (seeded, reproducible).
    MonteCarloOptions o;
    o.rays = 400000;
    o.seed = 5;
    auto two = polygonsOf(twoSquares());
    const point3 at = two[0].centroid;
    const double exact = pointToPolygon(at, two[0].normal, two[1].vertices);
    MonteCarloEstimate e = monteCarloPointToArea(at, two[0].normal, 1, two, o);
    EXPECT_NEAR(e.value, exact, 3 * e.standardError);
    EXPECT_NEAR(e.standardError, std::sqrt(exact * (1 - exact) / double(o.rays)), 1e-5);
    // A small plate just above the point hides the cone it subtends: its own factor from the
    // point (Lambert again, exact) is what the top square loses.
    std::vector<Polygon> scene = two;
    scene.push_back(polygon({{at.x - 0.05, at.y - 0.05, 0.2},
                             {at.x - 0.05, at.y + 0.05, 0.2},
                             {at.x + 0.05, at.y + 0.05, 0.2},
                             {at.x + 0.05, at.y - 0.05, 0.2}})); // faces down, towards the point
    const double hidden = pointToPolygon(at, two[0].normal, scene[2].vertices);
    e = monteCarloPointToArea(at, two[0].normal, 1, scene, o);
    ASSERT_GT(hidden, 0.1 * exact); // a plate that matters
    EXPECT_NEAR(e.value, exact - hidden, 3 * e.standardError);
}

TEST(MonteCarlo, OcclusionAndBackFaces) {
    MonteCarloOptions o;
    o.rays = 200000;
    // Two squares with a large plate between them: nothing gets through.
    auto scene = polygonsOf(twoSquares());
    scene.push_back(polygon({{-5, -5, 0.5}, {5, -5, 0.5}, {5, 5, 0.5}, {-5, 5, 0.5}}));
    EXPECT_EQ(monteCarloAreaToArea(scene[0], 0, 1, scene, o).value, 0.0);
    // The plate faces up (+z), away from the bottom square: its back receives nothing either.
    EXPECT_EQ(monteCarloAreaToArea(scene[0], 0, 2, scene, o).value, 0.0);
    // A half-plate over x < 0.5 hides part of the top square: strictly between 0 and C-11.
    auto half = polygonsOf(twoSquares());
    half.push_back(polygon({{-5, -5, 0.5}, {0.5, -5, 0.5}, {0.5, 5, 0.5}, {-5, 5, 0.5}}));
    MonteCarloEstimate e = monteCarloAreaToArea(half[0], 0, 1, half, o);
    EXPECT_GT(e.value, 0.02);
    EXPECT_LT(e.value + 3 * e.standardError, formFactorC11(1, 1, 1));
}

// In a closed cube every ray hits a face's front: each row sums to exactly 1, and each entry
// is within 4 standard errors of C-11 (opposite) or C-14 (adjacent): 30 entries are tested, so
// 3 would fail one of them about 8% of the time by chance alone (4: 0.2%). At 2 000 000 rays a
// row every entry is within 3 of its (then 4.5 times smaller) standard error.
TEST(MonteCarlo, ClosedCubeRowsSumToOne) {
    auto faces = polygonsOf(furnaceCube());
    MonteCarloOptions o;
    o.rays = 100000;
    MonteCarloRow row(faces, o);
    EXPECT_STREQ(row.name(), "montecarlo");
    std::vector<double> f;
    for (int i = 0; i < 6; ++i) {
        row.computeRow({faces[size_t(i)], 1, {i}, {}}, f);
        double sum = 0;
        for (int j = 0; j < 6; ++j) {
            sum += f[size_t(j)];
            if (j == i) continue;
            bool opposite =
                std::abs(glm::dot(faces[size_t(i)].normal, faces[size_t(j)].normal) + 1) < 1e-9;
            double exact = opposite ? formFactorC11(1, 1, 1) : formFactorC14(1, 1, 1);
            EXPECT_NEAR(f[size_t(j)], exact, 4 * row.standardErrors()[size_t(j)]) << i << "->" << j;
        }
        EXPECT_EQ(f[size_t(i)], 0.0);
        EXPECT_NEAR(sum, 1.0, 1e-12);
    }
}

TEST(MonteCarlo, SeededAndReproducible) {
    auto two = polygonsOf(twoSquares());
    MonteCarloOptions a;
    a.rays = 20000;
    a.seed = 5;
    MonteCarloOptions b = a;
    b.seed = 6;
    double x1 = monteCarloAreaToArea(two[0], 0, 1, two, a).value;
    double x2 = monteCarloAreaToArea(two[0], 0, 1, two, a).value;
    double y = monteCarloAreaToArea(two[0], 0, 1, two, b).value;
    EXPECT_EQ(x1, x2);
    EXPECT_NE(x1, y);
    a.rays = 0;
    EXPECT_THROW(monteCarloAreaToArea(two[0], 0, 1, two, a), InputError);
}

TEST(MonteCarlo, UniformPointsCoverThePolygonEvenly) {
    // A 2 x 1 quad: the mean of uniform points is its centroid; half of them have x < 1.
    Polygon quad = polygon({{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}});
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0, 1);
    const int n = 100000;
    point3 mean{0, 0, 0};
    int left = 0;
    for (int k = 0; k < n; ++k) {
        point3 p = uniformPointOn(quad, u(rng), u(rng), u(rng));
        mean += p / double(n);
        left += p.x < 1;
        ASSERT_GE(p.x, -1e-12);
        ASSERT_LE(p.x, 2 + 1e-12);
    }
    // Standard errors: x has sd 2/sqrt(12) = 0.577, y 0.289; the share of x < 1 sd 0.5/sqrt(n).
    EXPECT_NEAR(mean.x, 1, 4 * 0.577 / std::sqrt(n));
    EXPECT_NEAR(mean.y, 0.5, 4 * 0.289 / std::sqrt(n));
    EXPECT_NEAR(double(left) / n, 0.5, 4 * 0.5 / std::sqrt(n));
}
