// Nusselt's analogue: the projected area over pi is the exact point-to-polygon factor, and the
// course's cell-counting estimate on the base disk converges to it.
#include "core/formfactors/hemisphere.h"

#include "core/formfactors/formfactor_analytic.h"
#include "core/formfactors/lambert.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rad;

namespace {
// docs/ANALYTIC.md §1(e): the tilted quad, listed so that its front faces the origin.
std::vector<point3> tiltedQuad() {
    return {{-0.430537, 0.782085, 1.195071},
            {1.000156, 0.684324, 1.646250},
            {0.831808, -0.488803, 1.859397},
            {-0.598884, -0.391042, 1.408219}};
}
} // namespace

TEST(Hemisphere, ProjectedAreaOverPiIsTheExactFactor) {
    TangentFrame up = tangentFrame({0, 0, 0}, {0, 0, 1});
    // Unit square centred above the point at distance 1: 4 B3(0.5, 0.5, 1) (exact, 1e-12).
    std::vector<point3> square = {{-0.5, -0.5, 1}, {-0.5, 0.5, 1}, {0.5, 0.5, 1}, {0.5, -0.5, 1}};
    NusseltProjection p = projectNusselt(up, square, 8);
    EXPECT_NEAR(p.formFactor, 0.2394564705, 1e-10);
    // The outline lies on the unit hemisphere, and on the disk below it.
    ASSERT_EQ(p.onHemisphere.size(), 4u * 8u);
    for (size_t k = 0; k < p.onHemisphere.size(); ++k) {
        EXPECT_NEAR(glm::length(p.onHemisphere[k]), 1, 1e-12);
        EXPECT_GE(p.onHemisphere[k].z, 0);
        EXPECT_LE(glm::length(p.onDisk[k]), 1 + 1e-12);
    }
    // The tilted quad with a tilted normal (table value 0.1727211, 7 digits).
    TangentFrame tilted = tangentFrame({0, 0, 0}, {0.3, -0.2, 1}, 0.4);
    EXPECT_NEAR(projectNusselt(tilted, tiltedQuad()).formFactor, 0.1727211, 5e-7);
    // A perpendicular wall straddling nothing: the table's 0.0346487.
    std::vector<point3> wall = {{-0.7, 2, 0}, {0.9, 2, 0}, {0.9, 2, 1.3}, {-0.7, 2, 1.3}};
    EXPECT_NEAR(projectNusselt(up, wall).formFactor, 0.0346487, 5e-8);
    // The whole sky: a huge square above covers nearly the disk (F -> 1).
    std::vector<point3> sky = {{-1e4, -1e4, 1}, {-1e4, 1e4, 1}, {1e4, 1e4, 1}, {1e4, -1e4, 1}};
    EXPECT_NEAR(projectNusselt(up, sky).formFactor, 1, 1e-4);
    // The back of a polygon projects to nothing.
    std::vector<point3> back(square.rbegin(), square.rend());
    EXPECT_EQ(projectNusselt(up, back).formFactor, 0);
}

// The counting estimate's error is the cells cut by the outline, ~ perimeter x cell / pi: it
// falls about as 1/N. Assert it shrinks by at least 2x per 4x refinement and is below 2e-3 at
// N = 1024 (the outline is ~4 long on the disk, a cell 2e-3 wide, partial cells half-random).
TEST(Hemisphere, GridEstimateConvergesToTheExactValue) {
    TangentFrame up = tangentFrame({0, 0, 0}, {0, 0, 1});
    std::vector<point3> square = {{-0.5, -0.5, 1}, {-0.5, 0.5, 1}, {0.5, 0.5, 1}, {0.5, -0.5, 1}};
    TangentFrame tilted = tangentFrame({0, 0, 0}, {0.3, -0.2, 1}, 0.4);
    struct Case {
        TangentFrame frame;
        std::vector<point3> poly;
        double exact;
    };
    for (const Case& c : {Case{up, square, 0.2394564705}, Case{tilted, tiltedQuad(), 0.1727211}}) {
        double e16 = std::abs(nusseltGridEstimate(c.frame, c.poly, 16) - c.exact);
        double e64 = std::abs(nusseltGridEstimate(c.frame, c.poly, 64) - c.exact);
        double e256 = std::abs(nusseltGridEstimate(c.frame, c.poly, 256) - c.exact);
        double e1024 = std::abs(nusseltGridEstimate(c.frame, c.poly, 1024) - c.exact);
        EXPECT_LT(std::max(e256, e1024), std::max(e16, e64) / 2);
        EXPECT_LT(e1024, 2e-3);
        EXPECT_LT(e256, 8e-3);
    }
}
