// The image inset (gl/image_quad.h): a picture lands on the pixels asked, upright (its top row
// at the top), each image pixel a sharp square of one colour (nearest filtering).
#include "gl/image_quad.h"
#include "shell/common/headless.h"

#include <gtest/gtest.h>

using namespace rad;

namespace {

TEST(ImageQuad, DrawsThePictureUprightOnTheRectangleAsked) {
    const auto ctx = makeHeadlessContext(64, 32);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    // 2 x 2 picture: red, green on the top row; blue, white below.
    Image8 picture(2, 2);
    const std::uint8_t colours[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 255}};
    for (int i = 0; i < 4; ++i) {
        std::uint8_t* p = picture.at(i % 2, i / 2);
        p[0] = colours[i][0], p[1] = colours[i][1], p[2] = colours[i][2], p[3] = 255;
    }
    ImageQuad quad;
    quad.set(picture);
    quad.draw(16, 8, 32, 16, 64, 32); // x 16..48, y 8..24: each image pixel 16 x 8 screen pixels
    glFinish();
    Image8 shot = ctx->readPixels(); // top row first
    // Inside each quarter, away from its edges (a pixel either side of an edge may round
    // either way): exactly the image pixel's colour.
    for (int i = 0; i < 4; ++i) {
        int cx = 16 + 8 + 16 * (i % 2), cy = 8 + 4 + 8 * (i / 2);
        for (int dy = -2; dy <= 2; ++dy)
            for (int dx = -6; dx <= 6; ++dx) {
                const std::uint8_t* p = shot.at(cx + dx, cy + dy);
                for (int c = 0; c < 3; ++c)
                    EXPECT_EQ(p[c], colours[i][c]) << i << " " << dx << " " << dy;
            }
    }
    // Outside the rectangle: untouched (black).
    for (auto [x, y] : {std::pair{2, 2}, std::pair{60, 30}, std::pair{15, 16}, std::pair{48, 16},
                        std::pair{32, 7}, std::pair{32, 24}})
        EXPECT_EQ(shot.at(x, y)[0] + shot.at(x, y)[1] + shot.at(x, y)[2], 0) << x << ", " << y;
}

} // namespace
