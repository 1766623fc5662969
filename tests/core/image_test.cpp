// PNG and PFM round trips, and the atomic write that never leaves half a file.
#include "core/base/error.h"
#include "core/io/image.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace rad;

TEST(Image, PngRoundTripIsExact) {
    Image8 img(7, 5);
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 7; ++x) {
            auto* p = img.at(x, y);
            p[0] = std::uint8_t(x * 30), p[1] = std::uint8_t(y * 50), p[2] = std::uint8_t(x * y),
            p[3] = 255;
        }
    std::string path = std::string(RAD_TEST_OUT) + "/roundtrip.png";
    writePng(path, img);
    Image8 back = readPng(path);
    ASSERT_EQ(back.width, 7);
    ASSERT_EQ(back.height, 5);
    EXPECT_EQ(back.rgba, img.rgba);
}

TEST(Image, PfmRoundTripIsExactAndTopRowFirst) {
    ImageF img(4, 3);
    for (size_t i = 0; i < img.rgb.size(); ++i) img.rgb[i] = float(i) * 0.37f - 1.5f;
    std::string path = std::string(RAD_TEST_OUT) + "/roundtrip.pfm";
    writePfm(path, img);
    ImageF back = readPfm(path);
    ASSERT_EQ(back.width, 4);
    ASSERT_EQ(back.height, 3);
    EXPECT_EQ(back.rgb, img.rgb);
    EXPECT_EQ(std::filesystem::file_size(path),
              std::string("PF\n4 3\n-1.0\n").size() + 4 * 3 * 3 * 4);
}

TEST(Image, WriteIntoMissingFolderFailsCleanly) {
    std::string dir = std::string(RAD_TEST_OUT) + "/no-such-folder";
    try {
        writePng(dir + "/x.png", Image8(2, 2));
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(dir));
}
