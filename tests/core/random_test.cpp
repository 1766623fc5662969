// core/base/random.h: the generator is deterministic per seed and its streams differ, its doubles
// are uniform in [0, 1), the strata tile the unit square, and cosine-weighted directions have the
// moments of the density cos(theta)/pi.
#include "core/base/random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

namespace rad {
namespace {

TEST(Random, SplitMix64MatchesThePublishedSequence) {
    // The first outputs of SplitMix64 seeded with 0, from the reference implementation
    // (Vigna's splitmix64.c, state 0): an independent check of the constants and shifts.
    std::uint64_t s = 0;
    EXPECT_EQ(splitMix64(s), 0xE220A8397B1DCDAFull);
    EXPECT_EQ(splitMix64(s), 0x6E789E6AA1B965F4ull);
    EXPECT_EQ(splitMix64(s), 0x06C45D188009454Full);
}

TEST(Random, SameSeedSameSequenceOtherSeedOther) {
    std::uint64_t a = 42, b = 42, c = 43;
    std::vector<double> xa, xb, xc;
    for (int i = 0; i < 1000; ++i) xa.push_back(uniform01(a)), xb.push_back(uniform01(b));
    for (int i = 0; i < 1000; ++i) xc.push_back(uniform01(c));
    EXPECT_EQ(xa, xb);
    int same = 0;
    for (size_t i = 0; i < xa.size(); ++i) same += xa[i] == xc[i];
    EXPECT_EQ(same, 0); // 53-bit doubles: a chance collision has probability ~1e-13
    // The free function and the struct walk the same sequence.
    std::uint64_t s = 42;
    for (int i = 0; i < 1000; ++i) ASSERT_EQ(uniform01(s), xa[size_t(i)]);
}

TEST(Random, StreamsOfNeighbouringIndicesDiffer) {
    std::set<std::uint64_t> firsts;
    for (std::uint64_t i = 0; i < 4096; ++i) {
        std::uint64_t s = streamSeed(7, i);
        firsts.insert(splitMix64(s));
    }
    EXPECT_EQ(firsts.size(), 4096u); // SplitMix64's output map is a bijection of the state
}

// Neighbouring streams must be independent, not the same sequence shifted (SplitMix64 steps its
// state by a constant: streams seeded `index * constant` apart would repeat each other one draw
// later, and neighbouring pixels would share their errors). No draw of stream i + 1 may equal
// the next draw of stream i, and the correlation of the two streams' draws, over 256 pairs of
// streams of 64 draws (16 384 products), must be within 4 standard errors of 0: the product of
// two independent U(0,1) centred at 1/2 has a standard deviation of 1/12.
TEST(Random, NeighbouringStreamsAreIndependentNotShifted) {
    double sum = 0;
    int n = 0, shifted = 0;
    for (std::uint64_t i = 0; i < 256; ++i) {
        std::uint64_t a = streamSeed(3, i), b = streamSeed(3, i + 1);
        std::vector<double> da(65), db(65);
        for (int k = 0; k < 65; ++k) da[size_t(k)] = uniform01(a), db[size_t(k)] = uniform01(b);
        for (int k = 0; k < 64; ++k) {
            shifted += db[size_t(k)] == da[size_t(k + 1)];
            sum += (da[size_t(k)] - 0.5) * (db[size_t(k)] - 0.5);
            ++n;
        }
    }
    EXPECT_EQ(shifted, 0);
    EXPECT_LT(std::abs(sum / n), 4 * (1.0 / 12) / std::sqrt(double(n)));
}

TEST(Random, UniformHasTheMeanAndVarianceOfU01) {
    std::uint64_t r = 1;
    const int n = 200000;
    double sum = 0, sum2 = 0, lo = 1, hi = 0;
    for (int i = 0; i < n; ++i) {
        const double u = uniform01(r);
        sum += u, sum2 += u * u, lo = std::min(lo, u), hi = std::max(hi, u);
    }
    EXPECT_GE(lo, 0.0);
    EXPECT_LT(hi, 1.0);
    // Mean 1/2 and E[u²] = 1/3; standard errors sqrt(1/12 / n) and sqrt(4/45 / n): 4 of them.
    EXPECT_NEAR(sum / n, 0.5, 4 * std::sqrt(1.0 / 12 / n));
    EXPECT_NEAR(sum2 / n, 1.0 / 3, 4 * std::sqrt(4.0 / 45 / n));
}

TEST(Random, StrataSideRoundsToASquare) {
    EXPECT_EQ(strataSide(1), 1);
    EXPECT_EQ(strataSide(0), 1);
    EXPECT_EQ(strataSide(4), 2);
    EXPECT_EQ(strataSide(64), 8);
    EXPECT_EQ(strataSide(70), 8); // sqrt(70) = 8.37
    EXPECT_EQ(strataSide(73), 9); // sqrt(73) = 8.54
}

TEST(Random, StratifiedGridPutsOneSampleInEveryCell) {
    const int side = 16;
    std::uint64_t r = 3;
    std::vector<int> count(size_t(side * side), 0);
    for (int j = 0; j < side; ++j)
        for (int i = 0; i < side; ++i) {
            const double x = stratified(i, side, uniform01(r)),
                         y = stratified(j, side, uniform01(r));
            ASSERT_GE(x, 0.0);
            ASSERT_LT(x, 1.0);
            const int cx = int(x * side), cy = int(y * side);
            ASSERT_EQ(cx, i);
            ASSERT_EQ(cy, j);
            ++count[size_t(cy * side + cx)];
        }
    for (int c : count) EXPECT_EQ(c, 1);
    // The cell's ends: u = 0 is its lower edge, u -> 1 its upper one.
    EXPECT_DOUBLE_EQ(stratified(3, 8, 0.0), 3.0 / 8);
    EXPECT_DOUBLE_EQ(stratified(7, 8, 1.0), 1.0);
}

TEST(Random, ShadingBasisIsOrthonormalAndRightHanded) {
    const vec3 normals[] = {{0, 0, 1},
                            {1, 0, 0},
                            {0, -1, 0},
                            glm::normalize(vec3(1, 2, 3)),
                            glm::normalize(vec3(-0.6, 0.1, -0.2))};
    for (const vec3& n : normals) {
        const ShadingBasis b = shadingBasis(n);
        // Unit vectors built by normalize and cross: exact to a few ulps of 1.
        EXPECT_NEAR(glm::length(b.t1), 1, 1e-12);
        EXPECT_NEAR(glm::length(b.t2), 1, 1e-12);
        EXPECT_NEAR(glm::dot(b.t1, n), 0, 1e-12);
        EXPECT_NEAR(glm::dot(b.t2, n), 0, 1e-12);
        EXPECT_NEAR(glm::dot(b.t1, b.t2), 0, 1e-12);
        EXPECT_NEAR(glm::length(glm::cross(b.t1, b.t2) - n), 0, 1e-12);
    }
}

TEST(Random, CosineDirectionsHaveTheMomentsOfCosThetaOverPi) {
    // For density cos(theta)/pi on the hemisphere: E[cos] = 2/3, E[cos²] = 1/2, so
    // Var[cos] = 1/2 - 4/9 = 1/18; the tangential components have mean 0 and E[x²] = 1/4.
    const vec3 n = glm::normalize(vec3(0.3, -0.5, 0.8));
    const ShadingBasis b = shadingBasis(n);
    const int side = 100, count = side * side * 2;
    std::uint64_t r = 11;
    double sumCos = 0, sumX = 0, sumX2 = 0;
    int below = 0;
    for (int pass = 0; pass < 2; ++pass)
        for (int j = 0; j < side; ++j)
            for (int i = 0; i < side; ++i) {
                // Plain (unstratified) samples in the first pass, stratified in the second: both
                // are unbiased, so the 4-standard-error band of plain sampling holds for the sum.
                const double u1 = pass == 0 ? uniform01(r) : stratified(i, side, uniform01(r));
                const double u2 = pass == 0 ? uniform01(r) : stratified(j, side, uniform01(r));
                const vec3 d = cosineDirection(n, b.t1, b.t2, u1, u2);
                ASSERT_NEAR(glm::length(d), 1, 1e-12);
                const double c = glm::dot(d, n), x = glm::dot(d, b.t1);
                below += c < 0;
                sumCos += c, sumX += x, sumX2 += x * x;
            }
    EXPECT_EQ(below, 0);
    EXPECT_NEAR(sumCos / count, 2.0 / 3, 4 * std::sqrt(1.0 / 18 / count));
    // x = sin(theta) cos(phi): Var[x] = 1/4; Var[x²] = E[x⁴] - 1/16 = 1/8 - 1/16 = 1/16.
    EXPECT_NEAR(sumX / count, 0, 4 * std::sqrt(0.25 / count));
    EXPECT_NEAR(sumX2 / count, 0.25, 4 * std::sqrt(1.0 / 16 / count));
    // The overload that builds its own basis gives the same direction.
    const vec3 d1 = cosineDirection(n, 0.3, 0.7), d2 = cosineDirection(n, b.t1, b.t2, 0.3, 0.7);
    EXPECT_EQ(d1, d2);
}

TEST(Random, CosineDirectionEndsOfTheUnitSquare) {
    const vec3 n(0, 0, 1);
    const ShadingBasis b = shadingBasis(n);
    // u1 = 0 is the normal itself; u1 -> 1 lies in the tangent plane at angle 2 pi u2.
    EXPECT_EQ(cosineDirection(n, b.t1, b.t2, 0, 0.4), n);
    const vec3 edge = cosineDirection(n, b.t1, b.t2, 1, 0.25);
    EXPECT_NEAR(glm::dot(edge, n), 0, 1e-15);
    EXPECT_NEAR(glm::length(edge - b.t2), 0, 1e-15); // cos(pi/2) t1 + sin(pi/2) t2
}

} // namespace
} // namespace rad
