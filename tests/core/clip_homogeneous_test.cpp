// Clipping in homogeneous coordinates (core/geometry/clip_homogeneous.h): what is kept lies in the
// region, covers exactly the triangle's part of it (counted independently on a grid of points),
// keeps the triangle's facing, and every corner's point still transforms to its clip coordinates.
#include "core/geometry/clip_homogeneous.h"

#include <gtest/gtest.h>

#include <glm/mat4x4.hpp>

#include <cmath>
#include <random>

using namespace rad;

namespace {

// A fixed projective transform, so that clip = M (point, 1) can be checked after the cuts.
const glm::dmat4 M = [] {
    glm::dmat4 m(1.0);
    m[0] = {1.3, 0.2, 0.1, 0.05};
    m[1] = {-0.3, 1.1, 0.2, -0.02};
    m[2] = {0.4, -0.1, -1.2, -1.0};
    m[3] = {0.1, 0.3, -0.5, 0.6};
    return m;
}();

ClipCorner corner(const point3& p) {
    return {M * glm::dvec4(p, 1.0), p};
}

glm::dvec2 ndc(const glm::dvec4& c) {
    return {c.x / c.w, c.y / c.w};
}

double signedArea(const std::vector<glm::dvec2>& p) {
    double a = 0;
    for (size_t k = 0; k < p.size(); ++k) {
        const glm::dvec2 &u = p[k], &v = p[(k + 1) % p.size()];
        a += u.x * v.y - v.x * u.y;
    }
    return a / 2;
}

bool insideTriangle(const glm::dvec2& q, const std::array<glm::dvec2, 3>& t) {
    double s[3];
    for (int k = 0; k < 3; ++k) {
        const glm::dvec2 &a = t[size_t(k)], &b = t[size_t((k + 1) % 3)];
        s[k] = (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x);
    }
    return (s[0] >= 0 && s[1] >= 0 && s[2] >= 0) || (s[0] <= 0 && s[1] <= 0 && s[2] <= 0);
}

} // namespace

TEST(ClipHomogeneous, AnInsideTriangleIsKeptAsItIs) {
    const std::array<ClipCorner, 3> t{ClipCorner{{0, 0, 0, 1}, {1, 2, 3}},
                                      ClipCorner{{0.5, 0, 0, 1}, {4, 5, 6}},
                                      ClipCorner{{0, 0.5, 0.2, 1}, {7, 8, 9}}};
    EXPECT_TRUE(insideGuard(t, 2));
    const std::vector<ClipCorner> kept = clipToGuard(t, 2);
    ASSERT_EQ(kept.size(), 3u);
    for (size_t k = 0; k < 3; ++k) {
        EXPECT_EQ(kept[k].clip, t[k].clip);
        EXPECT_EQ(kept[k].point, t[k].point);
    }
}

TEST(ClipHomogeneous, KeepsExactlyThePartInTheRegion) {
    std::mt19937_64 rng(7);
    // Points on both sides of the eye's plane (w = 0 near z = 0.6) and wide of it: most
    // triangles are cut, by the sides, by the near plane or both.
    std::uniform_real_distribution<double> u(-8, 8), depth(-3, 1);
    const double guard = 2;
    int cut = 0, counted = 0;
    for (int trial = 0; trial < 200; ++trial) {
        std::array<ClipCorner, 3> t{corner({u(rng), u(rng), depth(rng)}),
                                    corner({u(rng), u(rng), depth(rng)}),
                                    corner({u(rng), u(rng), depth(rng)})};
        const std::vector<ClipCorner> kept = clipToGuard(t, guard);
        cut += !insideGuard(t, guard);
        for (const ClipCorner& c : kept) {
            // in the region (up to rounding), and still the transform of its point
            EXPECT_LE(std::abs(c.clip.x), guard * c.clip.w + 1e-9);
            EXPECT_LE(std::abs(c.clip.y), guard * c.clip.w + 1e-9);
            EXPECT_GE(c.clip.z + c.clip.w, -1e-9);
            const glm::dvec4 again = M * glm::dvec4(c.point, 1.0);
            for (int k = 0; k < 4; ++k) {
                EXPECT_NEAR(again[k], c.clip[k], 1e-9);
            }
        }
        // Only triangles wholly in front of the eye have a plain picture to count against.
        bool front = true;
        for (const ClipCorner& c : t) front = front && c.clip.w > 0 && c.clip.z + c.clip.w > 0;
        if (!front) continue;
        ++counted;
        const std::array<glm::dvec2, 3> picture{ndc(t[0].clip), ndc(t[1].clip), ndc(t[2].clip)};
        std::vector<glm::dvec2> keptPicture;
        for (const ClipCorner& c : kept) keptPicture.push_back(ndc(c.clip));
        // The area kept against a count of grid points in the triangle and the square: a grid of
        // step h misses at most about perimeter x h of area.
        const int n = 400;
        const double h = 2 * guard / n;
        int inside = 0;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                inside += insideTriangle({-guard + (i + 0.5) * h, -guard + (j + 0.5) * h}, picture);
        const double area = std::abs(signedArea(keptPicture));
        EXPECT_NEAR(area, inside * h * h, 8 * guard * 4 * h) << "trial " << trial;
        if (area > 1e-6) { // the facing is kept
            std::vector<glm::dvec2> whole(picture.begin(), picture.end());
            EXPECT_GT(signedArea(keptPicture) * signedArea(whole), 0) << "trial " << trial;
        }
    }
    EXPECT_GT(cut, 100) << "the trials should cut many triangles";
    EXPECT_GT(counted, 20) << "and many should be wholly in front, to count against";
}

TEST(ClipHomogeneous, ATriangleBehindTheEyeVanishes) {
    const std::array<ClipCorner, 3> t{ClipCorner{{0, 0, -2, 1}, {}}, ClipCorner{{1, 0, -3, 1}, {}},
                                      ClipCorner{{0, 1, -2.5, 1}, {}}};
    EXPECT_FALSE(insideGuard(t, 2));
    EXPECT_TRUE(clipToGuard(t, 2).empty());
}
