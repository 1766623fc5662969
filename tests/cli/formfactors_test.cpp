// `radiosity formfactors`, run as a user would: the JSON shape of issue 3, the values of
// docs/ANALYTIC.md §1 by each method, and one clear message for each bad option.
#include "support/run_command.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace radtest;
using json = nlohmann::json;

namespace {
const std::string exe = binary("radiosity");

json runJson(const std::string& args) {
    auto r = runCommand(exe + " formfactors " + args + " --json");
    EXPECT_EQ(r.status, 0) << r.err;
    return json::parse(r.out);
}
} // namespace

// Done when: the centre of the bottom square to the top square is 4 B3(0.5, 0.5, 1) =
// 0.2394565 (docs/ANALYTIC.md §1(a)); the hemicube must be within 0.5% at R = 256.
TEST(CliFormFactors, HemicubeTwoSquaresMatchesTheCentreValue) {
    json j = runJson("two-squares --method hemicube --hemicube 256");
    EXPECT_EQ(j["method"], "hemicube");
    EXPECT_EQ(j["resolution"], 256);
    ASSERT_EQ(j["patches"].size(), 2u);
    EXPECT_EQ(j["patches"][0]["name"], "bottom");
    EXPECT_EQ(j["patches"][1]["name"], "top");
    EXPECT_NEAR(j["patches"][0]["area"].get<double>(), 1.0, 1e-12);
    ASSERT_EQ(j["F"].size(), 2u);
    ASSERT_EQ(j["F"][0].size(), 2u);
    EXPECT_NEAR(j["F"][0][1].get<double>(), 0.2394565, 0.005 * 0.2394565);
    EXPECT_NEAR(j["F"][1][0].get<double>(), 0.2394565, 0.005 * 0.2394565);
    EXPECT_EQ(j["F"][0][0].get<double>(), 0.0); // a flat patch does not see itself
    // Exactly the keys of the issue, in its order.
    std::vector<std::string> keys;
    for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
    std::sort(keys.begin(), keys.end());
    EXPECT_EQ(keys, (std::vector<std::string>{"F", "method", "patches", "resolution"}));
}

// Done when: Monte Carlo (area to area, with occlusion) within 1% of C-11 = 0.1998249. With the
// default 10^6 rays the standard error is 0.0004 (0.2%), so 1% is 5 standard errors.
TEST(CliFormFactors, MonteCarloTwoSquaresMatchesC11) {
    json j = runJson("two-squares --method montecarlo");
    EXPECT_EQ(j["method"], "montecarlo");
    EXPECT_NEAR(j["F"][0][1].get<double>(), 0.1998249, 0.01 * 0.1998249);
    EXPECT_NEAR(j["F"][1][0].get<double>(), 0.1998249, 0.01 * 0.1998249);
    // Seeded: the same seed repeats, another one differs.
    json a = runJson("two-squares --method montecarlo --rays 1000 --seed 4");
    json b = runJson("two-squares --method montecarlo --rays 1000 --seed 4");
    json c = runJson("two-squares --method montecarlo --rays 1000 --seed 5");
    EXPECT_EQ(a["F"], b["F"]);
    EXPECT_NE(a["F"], c["F"]);
}

// Analytic: the exact centre value (1e-7: the printed value carries 17 digits, the reference 7),
// and with 16 x 16 samples the midpoint rule comes within 1e-3 of the area-to-area C-11 and C-14.
TEST(CliFormFactors, AnalyticCentreValueAndSampledAreaToArea) {
    json j = runJson("two-squares --method analytic");
    EXPECT_NEAR(j["F"][0][1].get<double>(), 0.2394565, 1e-7);
    json k = runJson("two-squares --method analytic --samples 16");
    EXPECT_NEAR(k["F"][0][1].get<double>(), 0.1998249, 1e-3);
    json p = runJson("perpendicular-squares --method analytic --samples 16");
    EXPECT_NEAR(p["F"][0][1].get<double>(), 0.2000438, 1e-3);
}

// A surface of several polygons names them surface#k; the matrix is square; the table prints.
TEST(CliFormFactors, CornellNamesEveryPolygonAndRowsAreFractions) {
    json j = runJson("cornell --method hemicube --hemicube 64");
    size_t n = j["patches"].size();
    ASSERT_GT(n, 8u);
    ASSERT_EQ(j["F"].size(), n);
    bool sawSuffix = false;
    for (auto& p : j["patches"])
        sawSuffix |= p["name"].get<std::string>().find('#') != std::string::npos;
    EXPECT_TRUE(sawSuffix);
    for (auto& row : j["F"]) {
        ASSERT_EQ(row.size(), n);
        double sum = 0;
        for (auto& x : row) {
            EXPECT_GE(x.get<double>(), 0.0);
            sum += x.get<double>();
        }
        // The box is open at the front: at most 1 (plus the exact table's rounding).
        EXPECT_LE(sum, 1 + 1e-9);
    }
    auto table = runCommand(exe + " formfactors two-squares");
    EXPECT_EQ(table.status, 0) << table.err;
    EXPECT_NE(table.out.find("bottom"), std::string::npos);
    EXPECT_NE(table.out.find("sum"), std::string::npos);
}

TEST(CliFormFactors, BadOptionsGetOneClearMessage) {
    struct Case {
        std::string args, mentions;
    };
    for (const Case& c :
         {Case{"two-squares --hemicube 3", "--hemicube"},
          Case{"two-squares --hemicube 0", "--hemicube"},
          Case{"two-squares --hemicube 100000", "--hemicube"},
          Case{"two-squares --hemicube abc", "--hemicube"},
          Case{"two-squares --samples 0", "--samples"}, Case{"two-squares --rays 0", "--rays"},
          Case{"two-squares --method magic", "--method"}, Case{"/no/such.obj", "/no/such.obj"}}) {
        auto r = runCommand(exe + " formfactors " + c.args);
        EXPECT_EQ(r.status, 1) << c.args;
        EXPECT_NE(r.err.find(c.mentions), std::string::npos) << c.args << ": " << r.err;
        EXPECT_TRUE(r.out.empty()) << c.args;
    }
    auto missing = runCommand(exe + " formfactors");
    EXPECT_EQ(missing.status, 2);
    EXPECT_NE(missing.err.find("usage:"), std::string::npos) << missing.err;
}
