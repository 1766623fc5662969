// The reference-image comparison (support/image_compare.h) sees brightness: a copy 20 % darker
// in linear light moves no pixel past the per-pixel threshold, and fails the photometric
// criterion; the same picture, or one with a few wrong pixels, passes it.
#include "core/display/tonemap.h"
#include "support/image_compare.h"

#include <gtest/gtest.h>

using namespace rad;

namespace {
// A smooth picture: sRGB values from 40 to 220 across, a colour that changes down the rows.
Image8 gradient() {
    Image8 img(200, 100);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            auto* p = img.at(x, y);
            p[0] = std::uint8_t(40 + 180 * x / (img.width - 1));
            p[1] = std::uint8_t(40 + 180 * y / (img.height - 1));
            p[2] = 120;
            p[3] = 255;
        }
    return img;
}
} // namespace

TEST(ImageCompare, TheSamePicturePasses) {
    auto c = radtest::compareImages(gradient(), gradient());
    EXPECT_TRUE(c.pass()) << c.summary();
    EXPECT_EQ(c.differing, 0u);
    EXPECT_DOUBLE_EQ(c.luminanceRatio, 1.0);
}

TEST(ImageCompare, APicture20PercentDarkerFailsOnlyThePhotometricCriterion) {
    Image8 ref = gradient(), dark = ref;
    for (size_t i = 0; i < dark.rgba.size(); ++i)
        if (i % 4 != 3)
            dark.rgba[i] =
                std::uint8_t(std::lround(255 * srgbEncode(0.8 * srgbDecode(ref.rgba[i] / 255.0))));
    auto c = radtest::compareImages(dark, ref);
    EXPECT_TRUE(c.pixelsPass) << c.summary(); // sRGB 220 -> 201 at most: under 48 levels
    EXPECT_FALSE(c.photometricPass) << c.summary();
    EXPECT_NEAR(c.luminanceRatio, 0.8, 0.01); // linear light scaled by 0.8, up to rounding
}

TEST(ImageCompare, AFewWrongPixelsPassThePhotometricCriterion) {
    // 20 of 20000 pixels (0.1 %) turned white: mean |difference| at most 0.001 x 215 = 0.2 level.
    Image8 ref = gradient(), spots = ref;
    for (int k = 0; k < 20; ++k) {
        auto* p = spots.at(10 * k, 50);
        p[0] = p[1] = p[2] = 255;
    }
    auto c = radtest::compareImages(spots, ref);
    EXPECT_EQ(c.differing, 20u);
    EXPECT_TRUE(c.pass()) << c.summary();
}
