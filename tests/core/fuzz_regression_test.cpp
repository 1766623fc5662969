// Inputs the fuzzer found crashing (tests/fuzz/regressions/), replayed through the loader and
// the mesher: each must load or fail with an InputError, nothing else.
#include "core/base/error.h"
#include "core/mesh/mesh.h"
#include "core/scene/obj_loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

TEST(FuzzRegressions, EveryFoundInputLoadsOrFailsCleanly) {
    namespace fs = std::filesystem;
    fs::path dir = fs::path(RAD_TEST_DATA).parent_path() / "fuzz" / "regressions";
    int count = 0;
    for (auto& entry : fs::directory_iterator(dir)) {
        std::ifstream in(entry.path(), std::ios::binary);
        std::ostringstream os;
        os << in.rdbuf();
        std::string input = os.str(), obj = input, mtl;
        bool hasMtl = false;
        if (auto sep = input.find("===MTL===\n"); sep != std::string::npos) {
            obj = input.substr(0, sep), mtl = input.substr(sep + 10), hasMtl = true;
        }
        try {
            rad::Scene s = rad::loadObjText(obj, entry.path().filename().string(), mtl, hasMtl);
            rad::Mesh m = rad::meshScene(s, {});
            EXPECT_NEAR(m.totalArea(), s.totalArea(), 1e-9 * s.totalArea()) << entry.path();
        } catch (const rad::InputError&) {
        }
        ++count;
    }
    EXPECT_GE(count, 1); // the folder is not empty
}
