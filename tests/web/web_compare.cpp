// The native half of the browser tests (scripts/web --check): tests/web/check.mjs has driven the
// pages in headless chromium and left, for each state it reached, the canvas (PNG) and the
// step's numbers; here each is held against the native build.
//  - A reference state (tests/reference/states.txt, 960x540): the page's canvas against the
//    committed reference with the tolerance the native references use (DemoReference: a
//    different rasteriser moves edge pixels, not the picture), and its numbers against the
//    native twin's of the same keys.
//  - Any other state (every step's first frame at 1024x768 and 1920x1080, the state after
//    l, n, p): the canvas against the native offscreen twin's image of the same size and keys.
//  - The numbers (Demo::values: step 3's sums of delta form factors, step 6's row and its sum,
//    step 7's residual after its sweeps, step 12's leaves and links): equal to the native
//    program's to 1e-6 relative, counts exactly; those drawn through a hemicube's item buffer
//    within what a rasteriser's tie rule can move (itemBufferTolerance).
//  - The frames shown right after n and p: not blank.
//  - A malformed OBJ given to step 11's page: the message shown there is the native loader's
//    (the paths aside: the page reads the file from its own file system).
// RAD_WEB_OUT names check.mjs's output folder; without it there is nothing to judge and the
// program says so and fails.
#include "core/base/error.h"
#include "core/io/image.h"
#include "core/scene/obj_loader.h"
#include "support/image_compare.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using namespace radtest;

namespace {

fs::path outDir() {
    const char* dir = std::getenv("RAD_WEB_OUT");
    return dir ? fs::path(dir) : fs::path();
}

nlohmann::json recordedStates() {
    std::ifstream in(outDir() / "states.json");
    if (!in) return nlohmann::json::array();
    return nlohmann::json::parse(in);
}

std::map<std::string, double> readValues(const fs::path& file) {
    std::map<std::string, double> v;
    std::ifstream in(file);
    std::string name;
    double value = 0;
    while (in >> name >> value) v[name] = value;
    return v;
}

// The native twin's image and numbers of the same state.
struct Native {
    fs::path png, values;
};
Native renderNative(const std::string& program, const std::string& keys, int w, int h,
                    const std::string& name) {
    const fs::path dir = fs::path(RAD_TEST_OUT) / "web-native";
    fs::create_directories(dir);
    Native n{dir / (name + ".png"), dir / (name + ".values")};
    std::string quoted = "'";
    for (char c : keys) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    quoted += "'";
    const std::string command = std::string(RAD_BIN_DIR) + "/" + program + "-offscreen --size " +
                                std::to_string(w) + "x" + std::to_string(h) + " --keys " + quoted +
                                " --out " + n.png.string() + " --values " + n.values.string();
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    return n;
}

// The numbers that come out of a hemicube's item buffer: step 6's row (F0, F1, ..., its sum and
// largest entry) and what step 7 solves from such rows. Both builds draw the same corners: the
// CPU cuts each triangle to its face's guard region and puts its corners on the grid of 1/16 of
// a cell (gl/hemicube_renderer.cpp), the coarsest sub-pixel grid OpenGL ES 3.0 allows, so
// llvmpipe (8 sub-pixel bits) and SwiftShader (4) decide every cell centre alike except where an
// edge passes exactly through one and their tie rules or last float bits differ. Measured on step
// 6's first state (both item buffers dumped, R = 64): 2 of 16 384 cells differ (before the
// snapping: 155, along element edges, and the row's sum 0.9522 against 0.9546). So step 6's
// numbers are held to a few cells: each within 4 cells of the largest delta form factor, 4 / (pi
// R^2) (the top face's centre cell), and the row in L1 within 8 such cells; step 7's, which sum
// rows of many hemicubes, within 1e-3 relative (measured: 2.1e-4 at most).
double itemBufferTolerance(const std::string& state, const std::string& name,
                           const std::map<std::string, double>& native) {
    if (state.rfind("06_hemicube_row", 0) == 0 && name != "resolution") {
        const double R = native.at("resolution");
        return 4 * 4 / (3.14159265358979 * R * R);
    }
    if (state.rfind("07_full_solve", 0) == 0 && name != "rows" && name != "sweeps")
        return 1e-3 * std::abs(native.at(name));
    return -1; // not drawn through an item buffer
}

// The states whose picture is not compared with the native one, and why (each is still drawn,
// checked not blank, and its numbers compared as above): step 12 with clustering decides its
// links by rays, which the web build casts through the suite's BVH and the native build through
// Embree: grazing rays at a cluster's edge differ (1 832 leaves against 1 842), and the picture
// by 1.6 levels on average. (Steps 6 and 9, whose false colours and next shooter follow the item
// buffer's cells, are compared since both builds draw the same cells.)
std::string pictureNotCompared(const std::string& state) {
    if (state == "12_hierarchical-2") return "clustered links are decided by rays (BVH, Embree)";
    return "";
}

// Counts that the ray caster decides (step 12 with clustering): within 1 %, the rest exact.
bool countFromRays(const std::string& state) {
    return state == "12_hierarchical-2";
}

// The numbers that count things (elements, links, sweeps): equal, not close.
bool isCount(const std::string& name) {
    for (const char* c : {"resolution", "rows", "sweeps", "leaves", "links", "cluster_links",
                          "patches", "elements", "user_scene"})
        if (name == c) return true;
    return false;
}

void expectSameValues(const std::map<std::string, double>& web,
                      const std::map<std::string, double>& native, const std::string& state) {
    EXPECT_EQ(web.size(), native.size()) << state << ": not the same numbers";
    double rowDistance = 0, rowCells = 0; // step 6: the row's L1 distance, one cell's largest F
    for (const auto& [name, expected] : native) {
        const auto found = web.find(name);
        ASSERT_NE(found, web.end()) << state << ": the page has no " << name;
        const double got = found->second;
        const double cells = itemBufferTolerance(state, name, native);
        if (cells >= 0) {
            if (name.size() > 1 && name[0] == 'F' && std::isdigit(name[1])) {
                rowDistance += std::abs(got - expected);
                rowCells = cells / 4;
            }
            EXPECT_NEAR(got, expected, cells) << state << ": " << name;
        } else if (countFromRays(state)) {
            // other links, so another sweep's change: only the counts are held (within 1 %)
            if (isCount(name)) {
                EXPECT_NEAR(got, expected, std::max(2.0, 0.01 * expected)) << state << ": " << name;
            }
        } else if (isCount(name)) {
            EXPECT_EQ(got, expected) << state << ": count " << name;
        } else {
            // 1e-6 relative: the two builds run the same code in the same order (one thread in
            // the page, and the native solves are deterministic); what may differ is the GPU's
            // rasterisation of the item buffer and libm's last bits
            EXPECT_NEAR(got, expected, 1e-6 * std::max(std::abs(expected), 1e-12))
                << state << ": " << name;
        }
    }
    if (rowCells > 0) {
        EXPECT_LE(rowDistance, 8 * rowCells)
            << state << ": the row moved by " << rowDistance << ", " << rowDistance / rowCells
            << " cells of the largest delta form factor";
    }
}

// The native references' tolerance (tests/support/image_compare.h) with two allowances for
// another rasteriser: SwiftShader antialiases the overlay's glyphs and the lines' edges a little
// differently from llvmpipe (mipmapped glyph atlas, line coverage), which moves up to ~0.6 % of
// a frame's pixels past 48 levels and its mean by up to ~1.1 levels (measured over the 13 steps
// and the 40 reference states) without moving a shape: 1 % of the pixels and 1.5 levels. The
// luminance criterion, which catches a picture lit differently, is unchanged.
const ImageTolerance webTolerance{48, 0.01, 1.5, 0.02};

void expectSamePicture(const fs::path& web, const fs::path& expected, const std::string& state) {
    const rad::Image8 a = rad::readPng(web.string());
    const rad::Image8 e = rad::readPng(expected.string());
    ASSERT_EQ(a.width, e.width) << state;
    ASSERT_EQ(a.height, e.height) << state;
    const ImageComparison c = compareImages(a, e, webTolerance);
    if (!c.pass()) {
        rad::OutputSet out;
        const fs::path diff = fs::path(RAD_TEST_OUT) / "web-native" / (state + "-diff.png");
        out.stage(out.add("diff", diff.string()), rad::pngBytes(c.diff));
        out.commit();
    }
    EXPECT_TRUE(c.pass()) << state << ": " << c.summary(webTolerance) << " (the page's " << web
                          << " against " << expected << ")";
}

// Not blank: at least 1 % of the pixels differ from the first one by more than 16 levels.
bool notBlank(const rad::Image8& img) {
    size_t differ = 0;
    const auto* first = img.at(0, 0);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const auto* p = img.at(x, y);
            int d = 0;
            for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(p[c]) - int(first[c])));
            differ += d > 16;
        }
    return double(differ) >= 0.01 * double(img.width) * double(img.height);
}

std::string withoutPaths(std::string message, const std::string& file) {
    for (size_t at; (at = message.find('/')) != std::string::npos;) {
        const size_t end = message.find(file, at);
        if (end == std::string::npos) break;
        message.erase(at, end - at);
    }
    while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
        message.pop_back();
    return message;
}

} // namespace

TEST(WebPages, TheBrowserTestsRan) {
    ASSERT_FALSE(outDir().empty()) << "RAD_WEB_OUT is not set: run scripts/web --check";
    const nlohmann::json states = recordedStates();
    // 13 steps at two sizes, the 40 reference states, the key walk, the two switch frames
    EXPECT_GE(states.size(), size_t(13 * 2 + 40 + 3)) << "states.json is incomplete";
}

TEST(WebPages, EveryStateMatchesTheNativeBuild) {
    for (const nlohmann::json& s : recordedStates()) {
        const std::string name = s["name"];
        if (s.contains("notBlank")) {
            EXPECT_TRUE(notBlank(rad::readPng((outDir() / (name + ".png")).string())))
                << name << ": the canvas is blank";
            continue;
        }
        if (!s.contains("program")) continue;
        const std::string program = s["program"], keys = s["keys"];
        const int w = s["width"], h = s["height"];
        SCOPED_TRACE(name);
        const Native native = renderNative(program, keys, w, h, name);
        const fs::path expected = s.contains("reference")
                                      ? fs::path(RAD_REFERENCE_DIR) / std::string(s["reference"])
                                      : native.png;
        const std::string why = pictureNotCompared(name);
        if (why.empty()) {
            expectSamePicture(outDir() / (name + ".png"), expected, name);
        } else {
            std::printf("web_compare: %s: picture not compared (%s)\n", name.c_str(), why.c_str());
            EXPECT_TRUE(notBlank(rad::readPng((outDir() / (name + ".png")).string()))) << name;
        }
        expectSameValues(readValues(outDir() / (name + ".values")), readValues(native.values),
                         name);
    }
}

TEST(WebPages, ABadSceneShowsTheLoadersMessage) {
    for (const nlohmann::json& s : recordedStates()) {
        if (!s.contains("message")) continue;
        const std::string file = s["file"];
        std::ifstream in(outDir() / std::string(s["message"]));
        std::stringstream shown;
        shown << in.rdbuf();
        std::string native;
        try {
            rad::loadObj((outDir() / file).string());
        } catch (const rad::InputError& e) {
            native = e.what();
        }
        ASSERT_FALSE(native.empty()) << file << " loads natively: it is not malformed";
        EXPECT_EQ(withoutPaths(shown.str(), file), withoutPaths(native, file));
        return;
    }
    FAIL() << "check.mjs recorded no bad-scene message";
}
