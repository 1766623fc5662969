// The defaults against an independent method: `radiosity solve` with no options (the hierarchical
// solve), and `--method progressive`, on the built-in Cornell box and on the same box read from
// scenes/cornell.obj, compared by `radiosity compare`
// with the path tracer's image (core/render/path_tracer.h: no mesh, no form factor, no hemicube)
// of the same camera. Measures: per surface, the camera-seen mean radiance of every band above
// 5% of the brightest; the image RMSE over the surfaces' interior pixels, relative to the
// reference's mean, with the references' own noise taken out (two tracer images with
// independent seeds: E[(a - r1)(a - r2)] is the squared error against the noiseless image).
//
// The reference: 128 x 128 pixels, 256 stratified paths per pixel, two seeds. Its per-pixel
// noise is about 7.5% of the mean (compare prints it); each pixel has its own random stream
// (core/base/random.h, streamSeed), so a surface's mean over its >= 700 interior pixels has a
// standard error of about 7.5% / sqrt(700) = 0.3%, and the noise-corrected RMSE an uncertainty of a
// few tenths of a percent. Everything here is seeded: the same build gives the same numbers.
//
// Tolerances. The defaults (since issue 23 the hierarchical solve: no hemicube, no GL): 1.5%
// per surface and 4% RMSE, the goal of 1% per surface with the final gather's seed
// spread of 0.2-0.4% as margin (measured at 128x128: worst surface 0.88% on the built-in box,
// 0.76% on the OBJ copy, RMSE 2.8% and 3.4%). The progressive solve (`--method progressive`,
// the default before): 2% and 5% (measured: 1.15% and 1.9%, RMSE 2.1% and 2.2%), and at
// --quality high 1% and 3.5% (0.75%, RMSE 0.4%); the final gather's seed alone moves these by
// 0.2-0.4% (docs/BENCHMARKS.md, "Start-up, and fewer rays in the gather's early pass"). The
// progressive solve's previous defaults (no contact cuts, elements of diagonal/20) fail them:
// 4.5% and 5.2% (docs/BENCHMARKS.md, "Accuracy at the defaults"). Without the contact cuts the
// hierarchy's floor leaves straddle the blocks' outlines and the short block is 2.2% bright at
// 2e-4 (docs/BENCHMARKS.md, "Hierarchical radiosity").
//
// The hierarchy against the progressive solver, two methods that share no form factor (links of
// Lambert's formula and rays against hemicubes) but the scene, the contact cuts and the final
// gather: at epsilon 5e-5 and --quality high, every surface's camera-seen mean within 1% of the
// other's (measured: 0.67%, left wall).
#include "support/run_command.h"

#include "core/io/image.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

using namespace radtest;

namespace {
const std::string exe = binary("radiosity");
const std::string out = std::string(RAD_TEST_OUT) + "/accuracy_";
const std::string objBox = std::string(RAD_REFERENCE_DIR) + "/../../scenes/cornell.obj";
const std::string publishedCamera = " --eye 278,273,-800 --target 278,273,0 --fov 39.3077";
const std::string size = " --size 128x128";

// The two references, rendered once for every test of this file.
const std::string& references() {
    static const std::string refs = [] {
        for (int seed : {1, 2}) {
            auto r = runCommand(exe + " pathtrace cornell" + size + " --spp 256 --quiet --seed " +
                                std::to_string(seed) + " --hdr " + out + "ref" +
                                std::to_string(seed) + ".pfm");
            EXPECT_EQ(r.status, 0) << r.err;
        }
        return out + "ref1.pfm " + out + "ref2.pfm";
    }();
    return refs;
}

nlohmann::json compare(const std::string& scene, const std::string& solveOptions,
                       const std::string& name) {
    auto s = runCommand(exe + " solve " + scene + size + solveOptions + " --quiet --hdr " + out +
                        name + ".pfm");
    EXPECT_EQ(s.status, 0) << s.err;
    std::string refs = references();
    const std::string second = refs.substr(refs.find(' ') + 1);
    refs = refs.substr(0, refs.find(' '));
    auto c = runCommand(exe + " compare cornell " + out + name + ".pfm " + refs + " --reference2 " +
                        second + " --json");
    EXPECT_EQ(c.status, 0) << c.err;
    return nlohmann::json::parse(c.out);
}

void expectWithin(const nlohmann::json& j, double perSurface, double rmse) {
    for (auto& s : j["surfaces"])
        for (auto& e : s["error"])
            if (!e.is_null()) {
                EXPECT_LE(std::fabs(e.get<double>()), perSurface) << s["name"] << ": " << e;
            }
    EXPECT_LE(j["rmse"].get<double>(), rmse);
    // The references' own noise, per pixel: below the RMSE asked of the solution
    EXPECT_LT(j["reference_noise"].get<double>(), 0.1);
}
} // namespace

// The local error of the defaults: every 16x16 block lying inside one surface (compare's
// blocks: at 128x128, 8 of them) within 3% of the references' mean luminance there.
void expectBlocksWithin(const nlohmann::json& j, double limit) {
    ASSERT_GT(j["blocks"]["count"].get<int>(), 0);
    for (auto& b : j["blocks"]["list"])
        EXPECT_LE(std::fabs(b["error"].get<double>()), limit)
            << b["surface"] << " at " << b["x"] << "," << b["y"];
}

TEST(CliAccuracy, DefaultsMatchThePathTracerOnTheBuiltInBox) {
    const nlohmann::json j = compare("cornell", "", "builtin");
    expectWithin(j, 0.015, 0.04);
    expectBlocksWithin(j, 0.03);
}

TEST(CliAccuracy, DefaultsMatchThePathTracerOnTheBoxReadFromObj) {
    const nlohmann::json j = compare(objBox, publishedCamera, "obj");
    expectWithin(j, 0.015, 0.04);
    expectBlocksWithin(j, 0.03);
}

// --refine-display (the leaves whose gathered corners disagree split after the gather, the new
// corners gathered) against the defaults, both against the path tracer over 8x8 blocks (the
// references' own block noise about 7.5% / 8 / sqrt 2 = 0.7%): the worst block and the RMSE
// smaller (measured: worst block 11.1% -> 6.8%, on the short block's face; RMSE 2.8% -> 2.2%),
// every surface still within the defaults' 1.5%.
TEST(CliAccuracy, RefineDisplayReducesTheLocalError) {
    const std::string refs = references();
    const std::string ref1 = refs.substr(0, refs.find(' ')), ref2 = refs.substr(refs.find(' ') + 1);
    auto measure = [&](const std::string& options, const std::string& name) {
        auto s = runCommand(exe + " solve cornell" + size + options + " --quiet --hdr " + out +
                            name + ".pfm");
        EXPECT_EQ(s.status, 0) << s.err;
        auto c = runCommand(exe + " compare cornell " + out + name + ".pfm " + ref1 +
                            " --reference2 " + ref2 + " --block 8 --json");
        EXPECT_EQ(c.status, 0) << c.err;
        return nlohmann::json::parse(c.out);
    };
    const auto plain = measure("", "blocks_plain"),
               refined = measure(" --refine-display 0.25", "blocks_refined");
    expectWithin(refined, 0.015, 0.04);
    const double before = std::fabs(plain["blocks"]["worst"]["error"].get<double>());
    const double after = std::fabs(refined["blocks"]["worst"]["error"].get<double>());
    EXPECT_LT(after, 0.8 * before) << before << " -> " << after;
    EXPECT_LT(refined["rmse"].get<double>(), 0.9 * plain["rmse"].get<double>());
}

// The block measure itself: a reference against itself has no error in any block; the same
// image 3% brighter is 3% off in every block (a block's mean luminance is linear in the pixels),
// and --max-block-error below that fails the comparison.
TEST(CliAccuracy, BlockErrorsMeasureTheMeanLuminanceOfEachBlock) {
    const std::string refs = references();
    const std::string ref1 = refs.substr(0, refs.find(' '));
    rad::ImageF brighter = rad::readPfm(ref1);
    for (float& x : brighter.rgb) x *= 1.03f;
    const std::string path = out + "brighter.pfm";
    {
        std::ofstream f(path, std::ios::binary);
        const std::string bytes = rad::pfmBytes(brighter);
        f.write(bytes.data(), std::streamsize(bytes.size()));
    }
    auto same = runCommand(exe + " compare cornell " + ref1 + " " + ref1 + " --json");
    ASSERT_EQ(same.status, 0) << same.err;
    const auto j0 = nlohmann::json::parse(same.out);
    ASSERT_GT(j0["blocks"]["count"].get<int>(), 0);
    EXPECT_EQ(j0["blocks"]["worst"]["error"].get<double>(), 0.0);
    auto bright = runCommand(exe + " compare cornell " + path + " " + ref1 + " --json");
    ASSERT_EQ(bright.status, 0) << bright.err;
    const auto j1 = nlohmann::json::parse(bright.out);
    EXPECT_EQ(j1["blocks"]["count"], j0["blocks"]["count"]);
    for (auto& b : j1["blocks"]["list"]) EXPECT_NEAR(b["error"].get<double>(), 0.03, 1e-5);
    EXPECT_NEAR(j1["blocks"]["p95"].get<double>(), 0.03, 1e-5);
    auto check =
        runCommand(exe + " compare cornell " + path + " " + ref1 + " --max-block-error 0.02");
    EXPECT_EQ(check.status, 1);
    EXPECT_NE(check.err.find("--max-block-error"), std::string::npos) << check.err;
}

TEST(CliAccuracy, QualityHighMatchesThePathTracerWithinOnePercent) {
    expectWithin(compare("cornell", " --quality high", "high"), 0.01, 0.035);
}

TEST(CliAccuracy, ProgressiveMatchesThePathTracer) {
    expectWithin(compare("cornell", " --method progressive", "progressive"), 0.02, 0.05);
}

TEST(CliAccuracy, ProgressiveMatchesThePathTracerOnTheBoxReadFromObj) {
    expectWithin(compare(objBox, publishedCamera + " --method progressive", "obj_progressive"),
                 0.02, 0.05);
}

TEST(CliAccuracy, HierarchicalAgreesWithTheProgressiveSolverWithinOnePercent) {
    for (const char* solve : {" --quality high", " --method hierarchical --epsilon 5e-5"}) {
        const std::string name = solve[3] == 'q' ? "agree_progressive" : "agree_hierarchical";
        auto s = runCommand(exe + " solve cornell" + size + solve + " --quiet --hdr " + out + name +
                            ".pfm");
        ASSERT_EQ(s.status, 0) << s.err;
    }
    auto c = runCommand(exe + " compare cornell " + out + "agree_hierarchical.pfm " + out +
                        "agree_progressive.pfm --json");
    ASSERT_EQ(c.status, 0) << c.err;
    const auto j = nlohmann::json::parse(c.out);
    ASSERT_GE(j["surfaces"].size(), 8u);
    for (auto& surface : j["surfaces"])
        for (auto& e : surface["error"])
            if (!e.is_null()) {
                EXPECT_LE(std::fabs(e.get<double>()), 0.01) << surface["name"] << ": " << e;
            }
}
