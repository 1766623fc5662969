// Tone mapping: the sRGB curve of IEC 61966-2-1, exposure, clamping, and an automatic exposure
// that puts a chosen percentile where asked.
#include "core/display/colour_scale.h"
#include "core/display/tonemap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace rad;

TEST(Tonemap, SrgbCurveHasItsPublishedValues) {
    EXPECT_DOUBLE_EQ(srgbEncode(0), 0);
    EXPECT_DOUBLE_EQ(srgbEncode(1), 1);
    // 0.5 linear is 0.7354 encoded; 0.18 (mid grey) is 0.4614: published sRGB values.
    EXPECT_NEAR(srgbEncode(0.5), 0.735357, 1e-6);
    EXPECT_NEAR(srgbEncode(0.18), 0.461356, 1e-6);
    // The two pieces meet at the break point (continuity to 1e-7).
    EXPECT_NEAR(12.92 * 0.0031308, 1.055 * std::pow(0.0031308, 1 / 2.4) - 0.055, 1e-7);
    for (double x : {0.0, 0.001, 0.01, 0.2, 0.7, 1.0})
        EXPECT_NEAR(srgbDecode(srgbEncode(x)), x, 1e-12);
}

TEST(Tonemap, ExposureScalesAndClampsAndBadValuesDoNotCrash) {
    Tonemap t{2.0};
    EXPECT_EQ(toByte(0.25, t), std::lround(255 * 0.735357)); // 2 * 0.25 = 0.5 linear
    EXPECT_EQ(toByte(10, t), 255);
    EXPECT_EQ(toByte(-1, t), 0);
    EXPECT_EQ(toByte(std::numeric_limits<double>::infinity(), t), 255);
    EXPECT_EQ(toByte(std::nan(""), t), 0);
    ImageF f(2, 1);
    f.at(1, 0)[1] = 0.5f;
    Image8 img = tonemapImage(f, Tonemap{1});
    EXPECT_EQ(img.at(0, 0)[0], 0);
    EXPECT_EQ(img.at(1, 0)[1], std::lround(255 * 0.735357));
    EXPECT_EQ(img.at(1, 0)[3], 255);
}

TEST(Tonemap, AutoExposurePutsThePercentileAtWhite) {
    std::vector<double> l;
    for (int i = 1; i <= 101; ++i) l.push_back(i); // percentile 0.95 of 1..101 is 96
    l.push_back(0);                                // ignored
    EXPECT_NEAR(autoExposure(l, 0.95, 0.9), 0.9 / 96, 1e-12);
    EXPECT_EQ(autoExposure({}, 0.95, 0.9), 1);
    EXPECT_NEAR(luminance(Rgb(1, 1, 1)), 1, 1e-12); // Rec. 709 weights sum to one
}

TEST(ColourScale, LogPositionsAreDecadesAndTheEndsAreTheStops) {
    ColourScale s{1e-3, 1, true};
    EXPECT_NEAR(s.position(1e-2), 1.0 / 3, 1e-12);
    EXPECT_EQ(s.position(1e-9), 0);
    EXPECT_EQ(s.position(0), 0);
    EXPECT_EQ(s.position(5), 1);
    EXPECT_NEAR(s.valueAt(2.0 / 3), 0.1, 1e-12);
    ColourScale lin{0, 4, false};
    EXPECT_NEAR(lin.position(1), 0.25, 1e-12);
    // The table's ends are the scale's ends, and it changes smoothly (no entry jumps).
    auto table = scaleTable(256);
    EXPECT_EQ(table.front(), scaleColour(0));
    EXPECT_EQ(table.back(), scaleColour(1));
    for (size_t i = 1; i < table.size(); ++i) EXPECT_LT(glm::length(table[i] - table[i - 1]), 0.05);
    ColourScale fit = fitScale({0.0, 0.02, 0.5, -1.0});
    EXPECT_EQ(fit.lo, 0.02);
    EXPECT_EQ(fit.hi, 0.5);
}
