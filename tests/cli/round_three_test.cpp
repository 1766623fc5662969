// Reliability, round three (issue 26), run as a user would: meshes with T-vertices solve, one
// camera check for every command, no output overwrites an input, compare refuses what it
// cannot judge, empty output names are refused, PFM inputs obey the input rules.
#include "support/run_command.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

using namespace radtest;
namespace fs = std::filesystem;

namespace {

const std::string exe = binary("radiosity");
const std::string cornellObj = std::string(RAD_REFERENCE_DIR) + "/../../scenes/cornell.obj";
const std::string cornellMtl = std::string(RAD_REFERENCE_DIR) + "/../../scenes/cornell.mtl";

std::string outDir(const std::string& name) {
    fs::path d = fs::path(RAD_TEST_OUT) / ("round3-" + name);
    fs::remove_all(d);
    fs::create_directories(d);
    return d.string() + "/";
}

// The Cornell box of scenes/ with one vertex more on the floor's front edge (the segment from
// vertex 1 to vertex 2, at its middle) and one on the light's first edge: the same geometry.
std::string tVertexCornell(const std::string& dir) {
    std::ifstream in(cornellObj);
    std::string text, line;
    int vertices = 0;
    while (std::getline(in, line)) vertices += line.rfind("v ", 0) == 0;
    in.clear(), in.seekg(0);
    const std::string floorVertex = std::to_string(vertices + 1),
                      lightVertex = std::to_string(vertices + 2);
    bool added = false;
    while (std::getline(in, line)) {
        if (!added && line.rfind("o ", 0) == 0) {
            text += "v 276.4 0 0\nv 343 548.8 279.5\n";
            added = true;
        }
        if (line == "f 1 2 3 4") line = "f 1 " + floorVertex + " 2 3 4";
        if (line == "f 5 6 7 8") line = "f 5 " + lightVertex + " 6 7 8";
        text += line + "\n";
    }
    fs::copy_file(cornellMtl, dir + "cornell.mtl", fs::copy_options::overwrite_existing);
    std::ofstream(dir + "t.obj") << text;
    return dir + "t.obj";
}

std::vector<double> floorRadiosity(const std::string& json) {
    const auto j = nlohmann::json::parse(json);
    for (const auto& s : j["surfaces"])
        if (s["name"] == "floor") return s["mean_radiosity"].get<std::vector<double>>();
    return {};
}

} // namespace

// Class 1: before, every method aborted in Embree (ray.valid()) during the final gather.
TEST(RoundThree, AFaceWithAVertexOnItsOwnEdgeSolvesAsWithout) {
    const std::string dir = outDir("t-vertex");
    const std::string t = tVertexCornell(dir);
    ASSERT_NE(slurp(t).find("f 1 37 2 3 4"), std::string::npos) << "the floor has its T-vertex";
    for (const char* method : {"progressive", "gauss-seidel", "hierarchical"}) {
        std::vector<double> floor[2];
        for (int k = 0; k < 2; ++k) {
            const std::string json = dir + method + std::to_string(k) + ".json";
            auto r = runCommand(exe + " solve " + (k ? t : cornellObj) +
                                " --quiet --size 32x32 --method " + method + " --stats " + json);
            ASSERT_EQ(r.status, 0) << method << ": " << r.err;
            EXPECT_EQ(slurp(json).find("null"), std::string::npos) << method;
            floor[k] = floorRadiosity(slurp(json));
            ASSERT_EQ(floor[k].size(), 3u) << method;
        }
        for (int c = 0; c < 3; ++c) {
            EXPECT_TRUE(std::isfinite(floor[1][size_t(c)])) << method;
            EXPECT_NEAR(floor[1][size_t(c)], floor[0][size_t(c)], 0.05 * floor[0][size_t(c)])
                << method << " band " << c;
        }
    }
    auto r = runCommand(exe + " render " + t + " --quiet --size 32x32 --image " + dir + "r.png");
    EXPECT_EQ(r.status, 0) << r.err;
}
