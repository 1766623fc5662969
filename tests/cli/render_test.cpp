// `radiosity render`, the two-pass method of step 13, run as a user would: the two-pass image,
// its HDR radiance and the radiosity-only view beside it, the progress bar, and one clear
// message for each bad option.
#include "support/run_command.h"

#include "core/io/image.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <regex>

using namespace radtest;

namespace {
const std::string exe = binary("radiosity");
const std::string out = std::string(RAD_TEST_OUT) + "/render_";
} // namespace

TEST(CliRender, CornellSpecularWritesTwoPassHdrAndRadiosityView) {
    auto r = runCommand(exe + " render cornell-specular --element-size 60 --size 96x72 --spp 1 " +
                        "--image " + out + "a.png --hdr " + out + "a.pfm --radiosity-image " + out +
                        "r.png");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("ray trace"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("100%"), std::string::npos) << r.err;
    const rad::ImageF hdr = rad::readPfm(out + "a.pfm");
    ASSERT_EQ(hdr.width, 96);
    ASSERT_EQ(hdr.height, 72);
    // The light is seen: its radiance is at least its emitted E/pi = (17, 12, 4).
    float brightest = 0;
    for (size_t i = 0; i < hdr.rgb.size(); i += 3) brightest = std::max(brightest, hdr.rgb[i]);
    EXPECT_GE(brightest, 17.0f);
    // The spheres are black in the radiosity-only view (no diffuse part) and not in the
    // two-pass image (a mirror and glass show the room).
    const rad::Image8 two = rad::readPng(out + "a.png"), rad = rad::readPng(out + "r.png");
    ASSERT_EQ(two.width, rad.width);
    ASSERT_EQ(two.height, rad.height);
    int filled = 0;
    for (size_t p = 0; p + 3 < two.rgba.size(); p += 4) {
        const bool blackRad = rad.rgba[p] + rad.rgba[p + 1] + rad.rgba[p + 2] == 0;
        const bool blackTwo = two.rgba[p] + two.rgba[p + 1] + two.rgba[p + 2] == 0;
        if (blackRad && !blackTwo) ++filled;
    }
    // Each sphere is about 1/25 of the view: several hundred pixels between them.
    EXPECT_GT(filled, 300);
}

// Issue 28: the headless context outlives the pipeline that owns the hemicube's GL objects. Mesa
// with MESA_DEBUG=1 reports every GL call made with no current context ("function is no-op"):
// when the context died first, the pipeline's destructor made 9 of them.
TEST(CliRender, HemicubeIsReleasedWhileItsContextLives) {
    auto r = runCommand("MESA_DEBUG=1 " + exe +
                        " render cornell-specular --element-size 120 --size 16x12 --spp 1 " +
                        "--quiet --image " + out + "context.png");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err.find("no-op"), std::string::npos) << r.err;
}

// The third view: --specular-paths on lets the radiosity pass count the light that reaches the
// room through the mirror and the glass, so the same view is brighter (measured on the full
// reference: 10-36% on every diffuse surface), and the floor under the glass sphere most.
TEST(CliRender, SpecularPathsBrightenTheRoom) {
    const std::string base = exe + " render cornell-specular --element-size 60 --size 64x48 " +
                             "--spp 1 --quiet --exposure 1 --hdr " + out;
    auto off = runCommand(base + "off.pfm");
    auto on = runCommand(base + "on.pfm --specular-paths on --specular-rays 4096");
    ASSERT_EQ(off.status, 0) << off.err;
    ASSERT_EQ(on.status, 0) << on.err;
    const rad::ImageF a = rad::readPfm(out + "off.pfm"), b = rad::readPfm(out + "on.pfm");
    double sumA = 0, sumB = 0;
    for (size_t i = 0; i < a.rgb.size(); ++i) sumA += a.rgb[i], sumB += b.rgb[i];
    // The light's own pixels are the same in both; the room around it gains.
    EXPECT_GT(sumB, 1.03 * sumA);
}

TEST(CliRender, BadOptionsAreOneClearMessage) {
    const std::string base = exe + " render cornell-specular --image " + out + "bad.png ";
    struct Case {
        std::string args, fragment;
    };
    for (const Case& c :
         std::vector<Case>{{"--spp 0", "--spp"},
                           {"--spp x", "--spp"},
                           {"--depth 65", "--depth"},
                           {"--size 0x4", "--size"},
                           {"--fov 200", "--fov"},
                           {"--up 0,0,1", "--up"},
                           {"--exposure -1", "--exposure"},
                           {"--element-size -2", "--element-size"},
                           {"--tolerance 2", "--tolerance"},
                           {"--specular-paths yes", "--specular-paths"},
                           {"--specular-paths on --specular-rays 0", "--specular-rays"}}) {
        auto r = runCommand(base + c.args);
        EXPECT_NE(r.status, 0) << c.args;
        EXPECT_NE(r.err.find(c.fragment), std::string::npos) << c.args << ": " << r.err;
        EXPECT_EQ(r.err.find("ray trace"), std::string::npos) << "checked before the work";
    }
    auto none = runCommand(exe + " render cornell-specular");
    EXPECT_EQ(none.status, 1);
    EXPECT_NE(none.err.find("nothing to write"), std::string::npos) << none.err;
    auto missing = runCommand(exe + " render no-such-scene --image " + out + "x.png");
    EXPECT_EQ(missing.status, 1);
    EXPECT_NE(missing.err.find("no-such-scene"), std::string::npos) << missing.err;
    // A bad material names its file and line.
    {
        std::ofstream(out + "glass.obj") << "mtllib render_glass.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\n"
                                         << "usemtl g\nf 1 2 3\n";
        std::ofstream(out + "glass.mtl") << "newmtl g\nKd 0 0 0\nillum 4\n";
    }
    auto glass = runCommand(exe + " render " + out + "glass.obj --image " + out + "x.png");
    EXPECT_EQ(glass.status, 1);
    EXPECT_NE(glass.err.find("render_glass.mtl:3"), std::string::npos) << glass.err;
    EXPECT_NE(glass.err.find("needs Ni"), std::string::npos) << glass.err;
}

// The radiosity pass is solve's progressive method, with its defaults (tools/command_support.h,
// firstPass: one place defines them; solve's own default method is the hierarchy, which casts
// rays where this pass draws hemicubes): the same mesh and the same shots as `solve --method
// progressive --final-gather 0` (the gather
// is solve's display, not its solution), which draws the elements' own solution as render reads
// it.
TEST(CliRender, TheRadiosityPassIsSolvesAtItsDefaults) {
    auto r = runCommand(exe + " render cornell-specular --size 16x12 --spp 1 --image " + out +
                        "defaults.png");
    ASSERT_EQ(r.status, 0) << r.err;
    std::smatch elements, shots;
    ASSERT_TRUE(std::regex_search(r.err, elements, std::regex("([0-9]+) elements"))) << r.err;
    ASSERT_TRUE(std::regex_search(r.err, shots, std::regex("([0-9]+) shots"))) << r.err;
    auto s = runCommand(
        exe + " solve cornell-specular --method progressive --final-gather 0 --quiet --stats " +
        out + "defaults.json");
    ASSERT_EQ(s.status, 0) << s.err;
    std::ifstream f(out + "defaults.json");
    const nlohmann::json j = nlohmann::json::parse(f);
    EXPECT_EQ(j["elements"].get<long>(), std::stol(elements[1].str()));
    EXPECT_EQ(j["iterations"].get<long>(), std::stol(shots[1].str()));
    EXPECT_EQ(j["hemicube"].get<int>(), 128);
}
