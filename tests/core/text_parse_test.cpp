// Option values: good ones parse exactly; bad ones name the option and quote the text.
#include "core/base/error.h"
#include "core/io/text_parse.h"

#include <gtest/gtest.h>

using namespace rad;

namespace {
void expectBad(auto fn, const char* fragment) {
    try {
        fn();
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}
} // namespace

TEST(TextParse, GoodValues) {
    EXPECT_EQ(parseVector3("278,273,-800", "--eye"), vec3(278, 273, -800));
    EXPECT_EQ(parseVector3("1e-3,0.5,+2", "--eye"), vec3(1e-3, 0.5, 2));
    auto s = parseImageSize("640x480", "--size", 16384);
    EXPECT_EQ(s.width, 640);
    EXPECT_EQ(s.height, 480);
    EXPECT_EQ(parseInteger("256", "--hemicube", 2, 4096), 256);
    EXPECT_DOUBLE_EQ(parseNumber("0.01", "--tolerance"), 0.01);
}

TEST(TextParse, BadValuesNameTheOption) {
    expectBad([] { parseVector3("1,2", "--eye"); },
              "--eye: expected three numbers x,y,z, got '1,2'");
    expectBad([] { parseVector3("1,2,3,4", "--up"); }, "--up");
    expectBad([] { parseVector3("1,,3", "--target"); }, "'1,,3'");
    expectBad([] { parseVector3("1,nan,3", "--eye"); }, "finite");
    expectBad([] { parseImageSize("0x0", "--size", 16384); }, "--size: expected a size WxH");
    expectBad([] { parseImageSize("640", "--size", 16384); }, "'640'");
    expectBad([] { parseImageSize("99999x10", "--size", 16384); }, "16384");
    expectBad([] { parseImageSize("-5x10", "--size", 16384); }, "--size");
    expectBad([] { parseInteger("12abc", "--hemicube", 2, 4096); }, "--hemicube");
    expectBad([] { parseInteger("99999999999999999999", "--rays", 1, 1000); }, "--rays");
    expectBad([] { parseNumber("", "--tolerance"); }, "--tolerance");
    expectBad([] { parseNumber("1e999", "--tolerance"); }, "finite");
}
