// The picture of a form-factor matrix (demo 7): entry (i, j) is the pixel at column j of row i,
// a positive entry takes the colour scale's colour at its position, zero and rows not yet built
// are black, every pixel is opaque.
#include "core/display/matrix_image.h"

#include <gtest/gtest.h>

using namespace rad;

TEST(MatrixImage, RowIDownColumnJAcrossUnbuiltRowsBlack) {
    const ColourScale scale{1e-4, 0.1, true};
    // Two of three rows built: F_01 = 0.01 (two decades above lo, position 2/3 of the log scale),
    // F_12 = 0.1 (the top); the rest zero, row 2 missing.
    const std::vector<std::vector<double>> rows{{0, 0.01, 0}, {0, 0, 0.1}};
    const Image8 img = matrixImage(rows, 3, scale);
    ASSERT_EQ(img.width, 3);
    ASSERT_EQ(img.height, 3);
    const auto expectColour = [&](int x, int y, const Rgb& c) {
        const std::uint8_t* px = img.at(x, y);
        EXPECT_EQ(px[0], std::uint8_t(c.r * 255)) << x << "," << y;
        EXPECT_EQ(px[1], std::uint8_t(c.g * 255)) << x << "," << y;
        EXPECT_EQ(px[2], std::uint8_t(c.b * 255)) << x << "," << y;
        EXPECT_EQ(px[3], 255) << x << "," << y;
    };
    EXPECT_NEAR(scale.position(0.01), 2.0 / 3.0, 1e-12); // log10: (-2 - -4) / (-1 - -4)
    expectColour(1, 0, scaleColour(2.0 / 3.0));          // F_01: row 0, column 1
    expectColour(2, 1, scaleColour(1.0));                // F_12: row 1, column 2
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 3; ++x)
            if (!(x == 1 && y == 0) && !(x == 2 && y == 1)) expectColour(x, y, Rgb(0.0));
}
