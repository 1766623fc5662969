// `radiosity solve`, run as a user would: the files it writes, what they hold, the physics they
// show end to end (hemicube rows + solver), and one clear message for each bad option.
#include "support/run_command.h"

#include "core/io/image.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

using namespace radtest;

namespace {
const std::string exe = binary("radiosity");
const std::string out = std::string(RAD_TEST_OUT) + "/solve_";

nlohmann::json readJson(const std::string& path) {
    return nlohmann::json::parse(slurp(path));
}

const nlohmann::json& surface(const nlohmann::json& stats, const std::string& name) {
    for (auto& s : stats["surfaces"])
        if (s["name"] == name) return s;
    static const nlohmann::json none;
    ADD_FAILURE() << "no surface " << name;
    return none;
}
} // namespace

TEST(CliSolve, CornellWritesImageHdrStatsAndPly) {
    auto r = runCommand(exe + " solve cornell --element-size 80 --size 128x128 --image " + out +
                        "c.png --hdr " + out + "c.pfm --stats " + out + "c.json --export " + out +
                        "c.ply");
    ASSERT_EQ(r.status, 0) << r.err;
    // The progress line names the phase and the unshot fraction.
    EXPECT_NE(r.err.find("progressive"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("unshot"), std::string::npos) << r.err;

    auto j = readJson(out + "c.json");
    for (const char* key : {"elements", "patches", "method", "iterations", "unshot_fraction",
                            "seconds", "history", "surfaces", "energy_watts"})
        EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j["method"], "progressive");
    EXPECT_LT(j["unshot_fraction"].get<double>(), 0.01); // the default stop
    EXPECT_EQ(j["history"].size(), j["iterations"].get<size_t>());
    for (const char* phase : {"mesh", "solve", "total"})
        EXPECT_TRUE(j["seconds"].contains(phase)) << phase;
    ASSERT_EQ(j["surfaces"].size(), 8u);
    // Areas as published (docs/ANALYTIC.md §4.2, mm²); the ceiling less the light's hole; the
    // floor less the blocks' footprints, which the contact cuts drop (their top faces' outlines
    // in x z by the shoelace formula: 27 633 and 27 626.5 mm²); a cut is refused only where it
    // would leave a piece under a millionth of an element (< 0.001 mm² here), so 1 mm² is ample.
    EXPECT_NEAR(surface(j, "floor")["area"].get<double>(), 308231.04 - 27633 - 27626.5, 1);
    EXPECT_NEAR(surface(j, "light")["area"].get<double>(), 13650, 1e-6);
    EXPECT_NEAR(surface(j, "ceiling")["area"].get<double>(), 310915.2 - 13650, 1);
    // Emitted power: E A = pi (17, 12, 4) W/m² x 0.01365 m².
    EXPECT_NEAR(j["energy_watts"]["emitted"][0].get<double>(),
                3.14159265358979323846 * 17 * 0.01365, 1e-9);
    // The box is open at the front: some light escapes, none is created.
    for (int c = 0; c < 3; ++c) {
        double emitted = j["energy_watts"]["emitted"][c],
               absorbed = j["energy_watts"]["absorbed"][c];
        EXPECT_LT(absorbed, emitted);
        EXPECT_GT(absorbed, 0.3 * emitted);
    }
    // Colour bleeding's sources: the red wall reflects red, the green wall green.
    auto red = surface(j, "left_wall")["mean_radiosity"],
         green = surface(j, "right_wall")["mean_radiosity"];
    EXPECT_GT(red[0].get<double>(), 5 * red[1].get<double>());
    EXPECT_GT(green[1].get<double>(), 1.5 * green[0].get<double>());

    // HDR: radiance B/pi. The light fills some pixels; its radiance is E/pi = (17, 12, 4) plus the
    // little it reflects (rho 0.78 of what it receives), so within [17, 17.5] in red.
    rad::ImageF hdr = rad::readPfm(out + "c.pfm");
    ASSERT_EQ(hdr.width, 128);
    float brightest = 0;
    for (size_t i = 0; i < hdr.rgb.size(); i += 3) brightest = std::max(brightest, hdr.rgb[i]);
    EXPECT_GE(brightest, 17.0f);
    EXPECT_LE(brightest, 17.5f);
    EXPECT_NEAR(surface(j, "light")["mean_radiance"][0].get<double>(), brightest, 0.05);
    // Colour bleeding seen: the floor's left part (next to the red wall) is redder than its right.
    auto redness = [&](int x0, int x1) {
        double sumR = 0, sumG = 0;
        for (int y = 115; y < 125; ++y)
            for (int x = x0; x < x1; ++x) sumR += hdr.at(x, y)[0], sumG += hdr.at(x, y)[1];
        return sumR / sumG;
    };
    EXPECT_GT(redness(8, 20), 1.05 * redness(108, 120));

    // What the camera sees per surface: pixels add up to at most the image, and the light (flat
    // up to its tiny reflected part) reads the same radiance seen or averaged over its area.
    long pixels = 0;
    for (auto& s : j["surfaces"]) pixels += s["camera_pixels"].get<long>();
    EXPECT_LE(pixels, 128 * 128);
    EXPECT_GT(surface(j, "back_wall")["camera_pixels"].get<long>(), 0);
    EXPECT_NEAR(surface(j, "light")["camera_mean_radiance"][0].get<double>(),
                surface(j, "light")["mean_radiance"][0].get<double>(), 0.01 * 17);

    rad::Image8 png = rad::readPng(out + "c.png");
    EXPECT_EQ(png.width, 128);

    // PLY: header with colours and float radiosity; one face per element, or more where an
    // element is fanned around its T-vertices (the contact cuts leave some) to draw no crack.
    std::string ply = slurp(out + "c.ply");
    EXPECT_EQ(ply.rfind("ply\nformat ascii 1.0\n", 0), 0u);
    EXPECT_NE(ply.find("property uchar red"), std::string::npos);
    EXPECT_NE(ply.find("property float radiosity_r"), std::string::npos);
    const size_t at = ply.find("element face ");
    ASSERT_NE(at, std::string::npos);
    EXPECT_GE(std::stoul(ply.substr(at + 13)), j["elements"].get<size_t>());
}

TEST(CliSolve, FurnaceGivesEOverOneMinusRhoWithEveryMethod) {
    // Closed cube, rho = 0.5, E = 1: B = 2 (docs/ANALYTIC.md §3.1). The hemicube's exact delta
    // factors sum to 1, so the per-face means are 2 up to the stop (unshot 1e-4: at most rho x
    // 1e-4 short) and the hemicube's aliasing on a closed box (far below 0.5%).
    for (const char* method : {"progressive", "gauss-seidel", "jacobi"}) {
        auto r = runCommand(
            exe + " solve furnace --quiet --element-size 0.25 --tolerance 1e-4 --method " + method +
            " --stats " + out + "f.json");
        ASSERT_EQ(r.status, 0) << method << ": " << r.err;
        EXPECT_EQ(r.err, ""); // --quiet
        auto j = readJson(out + "f.json");
        EXPECT_EQ(j["method"], method);
        EXPECT_EQ(j["surfaces"].size(), 6u);
        for (auto& s : j["surfaces"])
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(s["mean_radiosity"][c].get<double>(), 2.0, 0.01) << method;
        if (std::string(method) != "progressive") {
            EXPECT_LT(j["residual"].get<double>(), 1e-4);
        }
    }
}

TEST(CliSolve, AdaptiveSubdivisionAddsElements) {
    auto r = runCommand(
        exe +
        " solve cornell --quiet --element-size 100 --adaptive 0.3 --adaptive-passes 1 --stats " +
        out + "a.json --image " + out + "a.png --size 64x64");
    ASSERT_EQ(r.status, 0) << r.err;
    auto j = readJson(out + "a.json");
    EXPECT_GT(j["elements"].get<int>(), j["adaptive"]["elements_before"].get<int>());
    EXPECT_TRUE(j["seconds"].contains("adaptive"));
}

TEST(CliSolve, FullMatrixWithAdaptiveSubdivisionContinuesItsSolution) {
    // The closed cube (docs/ANALYTIC.md §5), one element per 0.5 patch, two passes of subdivision,
    // the matrix assembled again after each and the sweeps continued.
    for (const char* method : {"gauss-seidel", "jacobi"}) {
        auto r = runCommand(exe + " solve cube --method " + method +
                            " --element-size 0.5 --adaptive 0.08 --min-element-size 0.05 --stats " +
                            out + "m.json");
        ASSERT_EQ(r.status, 0) << method << ": " << r.err;
        EXPECT_NE(r.err.find("adaptive pass 1: split"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("adaptive pass 2: split"), std::string::npos) << r.err;
        auto j = readJson(out + "m.json");
        EXPECT_EQ(j["adaptive"]["elements_before"].get<int>(), 24);
        EXPECT_GT(j["elements"].get<int>(), 24);
        EXPECT_TRUE(j["converged"].get<bool>()) << method;
        // One history over the passes, its sweeps numbered on
        ASSERT_EQ(j["history"].size(), j["iterations"].get<size_t>());
        for (size_t k = 0; k < j["history"].size(); ++k)
            EXPECT_EQ(j["history"][k]["iteration"].get<size_t>(), k + 1);
        // Closed: nothing escapes but the hemicube rows' want of reciprocity between unequal
        // elements (each row from one element's centre): 0.09% measured, 0.5% allowed.
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(j["energy_watts"]["escaped"][c].get<double>(), 0, 0.005) << method;
    }
}

TEST(CliSolve, BadOptionsGetOneClearMessage) {
    struct Case {
        std::string args, names;
    } cases[] = {
        {"--hemicube 7", "--hemicube"},
        {"--hemicube 0", "--hemicube"},
        {"--element-size -1", "--element-size"},
        {"--patch-size -3", "--patch-size"},
        {"--tolerance 0", "--tolerance"},
        {"--tolerance -1", "--tolerance"},
        {"--size 0x0", "--size"},
        {"--size 64", "--size"},
        {"--eye 1,2", "--eye"},
        {"--target 1,2,x", "--target"},
        {"--up 0,0,0", "--up"},
        {"--fov 0", "--fov"},
        {"--method newton", "--method"},
        {"--shading phong", "--shading"},
        {"--exposure 0", "--exposure"},
        {"--max-iterations 0", "--max-iterations"},
        {"--adaptive 0", "--adaptive"},
        {"--order random", "--order"},
        {"--image /no/such/folder/x.png", "/no/such/folder"},
    };
    for (auto& c : cases) {
        auto r = runCommand(exe + " solve cornell --quiet " + c.args);
        EXPECT_EQ(r.status, 1) << c.args << ": " << r.err;
        EXPECT_NE(r.err.find(c.names), std::string::npos) << c.args << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << ": " << r.err;
    }
    auto missing = runCommand(exe + " solve /no/such/scene.obj");
    EXPECT_EQ(missing.status, 1);
    EXPECT_NE(missing.err.find("/no/such/scene.obj"), std::string::npos);
    auto unknown = runCommand(exe + " solve cornell --frobnicate");
    EXPECT_EQ(unknown.status, 2);
}

TEST(CliSolve, RefusesAFullMatrixAboveTheLimitAndSuggestsProgressive) {
    // Elements of 20 mm: about 8 000 elements, a 256 MB matrix, above a 1 MiB limit.
    auto r = runCommand(
        exe + " solve cornell --quiet --method gauss-seidel --element-size 20 --matrix-memory 1");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("bytes"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--matrix-memory"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("progressive"), std::string::npos) << r.err;
}

// The default method: the hierarchy (no mesh up front, no hemicube); a mesh option given without
// --method keeps the progressive solve those options belong to; --method always wins.
TEST(CliSolve, TheDefaultIsHierarchicalAndAMeshOptionChoosesProgressive) {
    const std::string stats = out + "default_method.json";
    auto method = [&](const std::string& options) {
        auto r = runCommand(exe + " solve cornell --quiet --final-gather 0 --size 16x16 " +
                            options + " --stats " + stats);
        EXPECT_EQ(r.status, 0) << options << "\n" << r.err;
        return readJson(stats)["method"].get<std::string>();
    };
    EXPECT_EQ(method(""), "hierarchical");
    EXPECT_EQ(method("--shading flat --contact-cuts off"), "hierarchical");
    EXPECT_EQ(method("--element-size 100"), "progressive");
    EXPECT_EQ(method("--hemicube 32 --element-size 100"), "progressive");
    EXPECT_EQ(method("--tolerance 0.05 --element-size 100"), "progressive");
    EXPECT_EQ(method("--method gauss-seidel --element-size 100"), "gauss-seidel");
    EXPECT_EQ(method("--method hierarchical --epsilon 1e-3"), "hierarchical");
}
