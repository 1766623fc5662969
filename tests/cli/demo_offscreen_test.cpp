// The offscreen twins as a user runs them: bad options and keys give one clear message and a
// non-zero status, never a crash or an image; a good run writes a PNG of the asked size; the
// language switch changes the overlay (the picture differs).
#include "core/io/image.h"
#include "support/run_command.h"

#include <gtest/gtest.h>

#include <filesystem>

using radtest::binary;
using radtest::runCommand;

namespace {
const std::string demo = binary("01_form_factor-offscreen");
std::string out(const std::string& name) {
    return std::string(RAD_TEST_OUT) + "/" + name;
}
} // namespace

TEST(DemoOffscreen, WritesAPngOfTheAskedSize) {
    std::filesystem::remove(out("size.png"));
    auto r = runCommand(demo + " --out " + out("size.png") + " --size 320x200");
    ASSERT_EQ(r.status, 0) << r.err;
    rad::Image8 img = rad::readPng(out("size.png"));
    EXPECT_EQ(img.width, 320);
    EXPECT_EQ(img.height, 200);
}

TEST(DemoOffscreen, BadOptionsNameTheOptionAndExit2) {
    struct Case {
        std::string args, mentions;
    } cases[] = {
        {"", "--out"},
        {"--out " + out("x.png") + " --size 0x10", "--size"},
        {"--out " + out("x.png") + " --size wide", "--size"},
        {"--out " + out("x.png") + " --lang de", "--lang"},
        {"--out " + out("x.png") + " --frobnicate", "--frobnicate"},
        {"--out " + out("x.png") + " --keys '<nope>'", "<nope>"},
        {"--out " + out("x.png") + " --keys 'k'", "'k'"},           // a key the demo does not use
        {"--out " + out("x.png") + " --keys '<orbit:1>'", "orbit"}, // a drag needs dx,dy
        {"--out", "--out"},
        {"--out " + out("x.jpg"), ".jpg"}, // PNG bytes in a .jpg: refused, not written
        {"--out " + out("x.png") + " --layout", "--layout"},
    };
    for (const Case& c : cases) {
        auto r = runCommand(demo + " " + c.args);
        EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
        EXPECT_NE(r.err.find(c.mentions), std::string::npos) << c.args << "\n" << r.err;
    }
}

TEST(DemoOffscreen, UnwritableOutputExits1WithThePath) {
    auto r = runCommand(demo + " --out /nonexistent-dir/x.png");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("/nonexistent-dir/x.png"), std::string::npos) << r.err;
}

TEST(DemoOffscreen, EnglishOverlayDiffersFromFrench) {
    ASSERT_EQ(runCommand(demo + " --size 480x270 --out " + out("fr.png")).status, 0);
    ASSERT_EQ(runCommand(demo + " --size 480x270 --lang en --out " + out("en.png")).status, 0);
    ASSERT_EQ(runCommand(demo + " --size 480x270 --keys l --out " + out("l.png")).status, 0);
    rad::Image8 fr = rad::readPng(out("fr.png")), en = rad::readPng(out("en.png")),
                l = rad::readPng(out("l.png"));
    EXPECT_NE(fr.rgba, en.rgba);
    EXPECT_EQ(en.rgba, l.rgba); // `l` is the same switch as --lang en
}
