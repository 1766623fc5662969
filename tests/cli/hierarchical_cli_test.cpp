// `radiosity solve --method hierarchical`, run as a user would: the image, the statistics
// (links, leaves, iterations, seconds), the physics end to end, and one message per bad option.
#include "support/run_command.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>

using namespace radtest;

namespace {
const std::string exe = binary("radiosity");
const std::string out = std::string(RAD_TEST_OUT) + "/hier_";
} // namespace

TEST(CliHierarchical, CornellWritesImageAndStats) {
    auto r = runCommand(exe + " solve cornell --method hierarchical --size 96x96 --image " + out +
                        "c.png --stats " + out + "c.json --export " + out + "c.ply");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("links"), std::string::npos) << r.err;
    const auto j = nlohmann::json::parse(slurp(out + "c.json"));
    for (const char* key : {"links", "leaves", "iterations", "seconds", "residual", "surfaces",
                            "energy_watts", "t_vertices", "history"})
        EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j["method"], "hierarchical");
    EXPECT_TRUE(j["converged"].get<bool>());
    EXPECT_EQ(j["elements"], j["leaves"]);
    // Far fewer links than the n² pairs of leaves a full matrix would couple
    const double n = j["leaves"].get<double>();
    EXPECT_LT(j["links"].get<double>(), 0.05 * n * n);
    // Emitted power: E A = pi (17, 12, 4) W/m² x 0.01365 m² (docs/ANALYTIC.md §4.2); the box is
    // open at the front, so some escapes and none is created.
    EXPECT_NEAR(j["energy_watts"]["emitted"][0].get<double>(), 3.14159265358979 * 17 * 0.01365,
                1e-9);
    for (int c = 0; c < 3; ++c) {
        EXPECT_GT(j["energy_watts"]["escaped"][c].get<double>(), 0);
        EXPECT_LT(j["energy_watts"]["absorbed"][c].get<double>(),
                  j["energy_watts"]["emitted"][c].get<double>());
    }
    EXPECT_FALSE(slurp(out + "c.png").empty());
    EXPECT_FALSE(slurp(out + "c.ply").empty());
}

TEST(CliHierarchical, FurnaceMeansAreEOverOneMinusRho) {
    // Every face: E = 1, rho = 0.5, so B = 2; the means within 2% (the links' factor
    // estimates, see tests/core/hierarchical_test.cpp), with clustering on and off.
    for (const char* clustering : {"off", "on"}) {
        auto r = runCommand(exe + " solve furnace --quiet --method hierarchical --clustering " +
                            clustering + " --stats " + out + "f.json");
        ASSERT_EQ(r.status, 0) << r.err;
        const auto j = nlohmann::json::parse(slurp(out + "f.json"));
        for (auto& s : j["surfaces"])
            EXPECT_NEAR(s["mean_radiosity"][0].get<double>(), 2.0, 0.04) << clustering;
    }
}

TEST(CliHierarchical, BadOptionsGetOneClearMessage) {
    struct Case {
        const char* args;
        const char* names;
    };
    const Case cases[] = {
        {"--epsilon 0", "--epsilon"},
        {"--epsilon 2", "--epsilon"},
        {"--epsilon x", "--epsilon"},
        {"--min-area -1", "--min-area"},
        {"--clustering maybe", "--clustering"},
        {"--tolerance 0", "--tolerance"},
        {"--oracle bf", "--oracle"},
        {"--contact-cuts maybe", "--contact-cuts"},
    };
    for (auto& c : cases) {
        auto r = runCommand(exe + " solve cornell --quiet --method hierarchical " + c.args);
        EXPECT_EQ(r.status, 1) << c.args << ": " << r.err;
        EXPECT_NE(r.err.find(c.names), std::string::npos) << c.args << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << ": " << r.err;
    }
}

TEST(CliHierarchical, FormFactorOracleIsNamedInTheStats) {
    // --oracle form-factor: epsilon is then a form factor (default 0.05), and the stats say so
    auto r = runCommand(exe +
                        " solve cornell --quiet --method hierarchical --oracle form-factor "
                        "--final-gather 0 --size 32x32 --stats " +
                        out + "ff.json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(slurp(out + "ff.json"));
    EXPECT_EQ(j["oracle"], "form-factor");
    EXPECT_DOUBLE_EQ(j["epsilon"].get<double>(), 0.05);
    EXPECT_TRUE(j["converged"].get<bool>());
}

// --refine-display: the leaves split after the gather are elements of the outputs (more elements
// than leaves, the splits counted in the stats, each surface's mean B unchanged); a bad value or
// no gather to refine is one clear message.
TEST(CliHierarchical, RefineDisplaySplitsLeavesAfterTheGather) {
    const std::string plain = out + "refine0.json", refined = out + "refine1.json";
    const std::string base = exe + " solve cornell --quiet --size 32x32 --stats ";
    ASSERT_EQ(runCommand(base + plain).status, 0);
    auto r = runCommand(base + refined + " --refine-display 0.15");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto a = nlohmann::json::parse(slurp(plain)), b = nlohmann::json::parse(slurp(refined));
    EXPECT_EQ(b["leaves"], a["leaves"]);
    const size_t split = b["refine_display"]["split"].get<size_t>();
    EXPECT_GT(split, 0u);
    EXPECT_EQ(b["elements"].get<size_t>(), a["elements"].get<size_t>() + 3 * split);
    // Each surface's area-weighted mean of B is unchanged: the children carry their parent's B
    ASSERT_EQ(b["surfaces"].size(), a["surfaces"].size());
    for (size_t k = 0; k < a["surfaces"].size(); ++k)
        for (int c = 0; c < 3; ++c) {
            const double before = a["surfaces"][k]["mean_radiosity"][c].get<double>();
            EXPECT_NEAR(b["surfaces"][k]["mean_radiosity"][c].get<double>(), before,
                        1e-9 * (1 + before))
                << a["surfaces"][k]["name"];
        }
    for (const char* bad :
         {" --refine-display 0", " --refine-display x", " --refine-display 0.1 --final-gather 0"}) {
        auto e = runCommand(exe + " solve cornell --quiet" + bad);
        EXPECT_EQ(e.status, 1) << bad;
        EXPECT_NE(e.err.find("--refine-display"), std::string::npos) << bad << ": " << e.err;
        EXPECT_EQ(std::count(e.err.begin(), e.err.end(), '\n'), 1) << e.err;
    }
}
