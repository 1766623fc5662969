// Reliability, round three (issue 26), run as a user would: meshes with T-vertices solve, one
// camera check for every command, no output overwrites an input, compare refuses what it
// cannot judge, empty output names are refused, PFM inputs obey the input rules.
#include "support/run_command.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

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

namespace {

// A PFM of w x h pixels, every value `value`, except pixel 0's red, which is `first`.
std::string writePfm(const std::string& path, int w, int h, float value, float first) {
    std::vector<float> px(size_t(w) * size_t(h) * 3, value);
    px[0] = first;
    std::ofstream f(path, std::ios::binary);
    f << "PF\n" << w << " " << h << "\n-1\n";
    f.write(reinterpret_cast<const char*>(px.data()), std::streamsize(px.size() * sizeof(float)));
    return path;
}

size_t lines(const std::string& s) {
    return size_t(std::count(s.begin(), s.end(), '\n'));
}

} // namespace

// Class 5: a NaN image passed --max-rmse 0.01 --max-error 0.01 ("RMSE nan%").
TEST(RoundThree, CompareRefusesImagesThatAreNotFiniteNumbers) {
    const std::string dir = outDir("compare-nan");
    const std::string good = dir + "good.pfm";
    auto r = runCommand(exe + " solve cornell --quiet --size 32x32 --hdr " + good);
    ASSERT_EQ(r.status, 0) << r.err;
    const float nan = std::nanf(""), inf = INFINITY;
    for (float bad : {nan, inf}) {
        const std::string all = writePfm(dir + "all.pfm", 32, 32, bad, bad);
        const std::string one = writePfm(dir + "one.pfm", 32, 32, 0.1f, bad);
        for (const std::string& args : {all + " " + good, good + " " + all, good + " " + one}) {
            r = runCommand(exe + " compare cornell " + args +
                           " --max-rmse 0.01 --max-error 0.01 --json");
            EXPECT_EQ(r.status, 1) << args << "\n" << r.out;
            EXPECT_EQ(lines(r.err), 1u) << r.err;
            EXPECT_NE(r.err.find("NaN or infinite"), std::string::npos) << r.err;
            EXPECT_EQ(r.out, "") << "no table, no JSON for an image that cannot be judged";
        }
    }
    // The good image against itself passes the tightest limits
    r = runCommand(exe + " compare cornell " + good + " " + good + " --max-rmse 0 --max-error 0");
    EXPECT_EQ(r.status, 0) << r.err;
}

// Class 18: compare checked its limits after printing its table, and took a negative one.
TEST(RoundThree, CompareChecksItsLimitsBeforeItsWork) {
    const std::string dir = outDir("compare-limits");
    const std::string img = writePfm(dir + "a.pfm", 32, 32, 0.1f, 0.1f);
    for (const std::string opt :
         {"--max-rmse -0.01", "--max-error -1", "--max-rmse nan", "--max-error x"}) {
        auto r = runCommand(exe + " compare cornell " + img + " " + img + " " + opt);
        EXPECT_EQ(r.status, 1) << opt;
        EXPECT_EQ(r.out, "") << opt << ": nothing printed before the refusal";
        EXPECT_EQ(lines(r.err), 1u) << r.err;
        EXPECT_NE(r.err.find(opt.substr(0, opt.find(' '))), std::string::npos) << r.err;
    }
    // Checked before the images are read: a missing image is not what is reported
    auto r = runCommand(exe + " compare cornell missing.pfm missing.pfm --max-rmse -1");
    EXPECT_NE(r.err.find("--max-rmse"), std::string::npos) << r.err;
}

// Classes 2 and 18: pathtrace and compare took --eye 1e20 and aborted in Embree; their --up
// messages differed from solve's. One check: the same refusal, word for word, from each.
TEST(RoundThree, EveryCommandChecksTheCameraAlike) {
    const std::string dir = outDir("camera");
    const std::string img = writePfm(dir + "a.pfm", 16, 16, 0.1f, 0.1f);
    const std::map<std::string, std::string> commands = {
        {"solve", "solve cornell --quiet --size 16x16 --image " + dir + "s.png"},
        {"render", "render cornell --quiet --size 16x16 --image " + dir + "r.png"},
        {"pathtrace", "pathtrace cornell --quiet --size 16x16 --spp 1 --hdr " + dir + "p.pfm"},
        {"compare", "compare cornell " + img + " " + img}};
    for (const char* bad :
         {"--eye 1e20,0,0", "--eye 1e30,1,1", "--eye 1e300,0,0", "--target -1e20,0,0", "--up 0,0,0",
          "--up 0,0,1", "--fov 180", "--eye 278,273,0 --target 278,273,0"}) {
        std::string first;
        for (const auto& [name, command] : commands) {
            auto r = runCommand(exe + " " + command + " " + bad);
            EXPECT_EQ(r.status, 1) << name << " " << bad << ": " << r.err;
            EXPECT_EQ(lines(r.err), 1u) << name << " " << bad << ": " << r.err;
            if (first.empty()) first = r.err;
            EXPECT_EQ(r.err, first) << name << " " << bad;
        }
        for (const char* f : {"s.png", "r.png", "p.pfm"}) EXPECT_FALSE(fs::exists(dir + f)) << f;
    }
    // A tiny but valid up vector is a direction for every command
    for (const auto& [name, command] : commands) {
        auto r = runCommand(exe + " " + command + " --up 1e-200,1e-200,0");
        EXPECT_EQ(r.status, 0) << name << ": " << r.err;
    }
}

// Class 4: outputs were never compared with inputs: --stats s.obj replaced the scene with JSON,
// --export m.mtl the material file, a demo's --out ./demo its own binary. Each spelling of an
// input (itself, ./, a symbolic link, a hard link, sub/..) is refused, and the file is intact.
TEST(RoundThree, NoOutputReplacesAnInputWhateverItsSpelling) {
    const std::string dir = outDir("inputs");
    const std::string scene = tVertexCornell(dir); // t.obj and cornell.mtl
    fs::create_directories(dir + "sub");
    fs::create_symlink("t.obj", dir + "link.obj");
    fs::create_hard_link(dir + "cornell.mtl", dir + "hard.mtl");
    const std::string program = dir + "radiosity-copy", demo = dir + "demo-copy";
    fs::copy_file(exe, program);
    fs::copy_file(binary("11_scenes-offscreen"), demo);
    const std::string objBytes = slurp(scene), mtlBytes = slurp(dir + "cornell.mtl"),
                      programBytes = slurp(program), demoBytes = slurp(demo);
    const std::string cd = "cd " + dir + " && ";
    const std::string solve = cd + exe + " solve t.obj --quiet --size 16x16 ";
    const std::vector<std::string> cases = {
        solve + "--stats t.obj",
        solve + "--stats ./t.obj",
        solve + "--hdr link.obj",
        solve + "--export sub/../cornell.mtl",
        solve + "--image hard.mtl",
        solve + "--image ok.png --stats " + dir + "cornell.mtl",
        cd + exe + " render t.obj --quiet --size 16x16 --image cornell.mtl",
        cd + exe + " pathtrace t.obj --quiet --size 16x16 --spp 1 --hdr ./t.obj",
        cd + program + " solve cornell --quiet --size 16x16 --stats radiosity-copy",
        cd + demo + " --size 32x32 --out ./demo-copy",
    };
    for (const std::string& c : cases) {
        auto r = runCommand(c);
        EXPECT_EQ(r.status, 1) << c << "\n" << r.err;
        EXPECT_EQ(lines(r.err), 1u) << c << "\n" << r.err;
        EXPECT_NE(r.err.find("an input of this run"), std::string::npos) << c << "\n" << r.err;
    }
    EXPECT_TRUE(slurp(scene) == objBytes);
    EXPECT_TRUE(slurp(dir + "cornell.mtl") == mtlBytes);
    EXPECT_TRUE(slurp(program) == programBytes);
    EXPECT_TRUE(slurp(demo) == demoBytes);
    EXPECT_TRUE(fs::is_symlink(dir + "link.obj"));
    EXPECT_FALSE(fs::exists(dir + "ok.png")) << "the whole set is refused";
    // A new file beside the inputs is written as before
    auto r = runCommand(solve + "--stats t.json");
    EXPECT_EQ(r.status, 0) << r.err;
}

// Class 15: an empty output name wrote nothing and exited 0.
TEST(RoundThree, AnEmptyOutputNameIsRefused) {
    const std::string dir = outDir("empty-names");
    const std::string png = dir + "a.png";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"solve cornell --quiet --size 16x16 --image ''", "--image"},
        {"solve cornell --quiet --size 16x16 --stats '' --image " + png, "--stats"},
        {"solve cornell --quiet --size 16x16 --hdr '' --image " + png, "--hdr"},
        {"solve cornell --quiet --size 16x16 --export '' --image " + png, "--export"},
        {"solve cornell --quiet --method hierarchical --stats '' --image " + png, "--stats"},
        {"render cornell --quiet --size 16x16 --image ''", "--image"},
        {"pathtrace cornell --quiet --size 16x16 --spp 1 --hdr ''", "--hdr"},
        {"pathtrace cornell --quiet --size 16x16 --spp 1 --image '' --hdr " + dir + "p.pfm",
         "--image"},
    };
    for (const auto& [args, option] : cases) {
        auto r = runCommand(exe + " " + args);
        EXPECT_EQ(r.status, 1) << args << "\n" << r.err;
        EXPECT_EQ(r.err, "radiosity: " + option + " '': an empty file name\n") << args;
    }
    auto r =
        runCommand(binary("11_scenes-offscreen") + " --size 32x32 --out " + png + " --layout ''");
    EXPECT_EQ(r.status, 2) << r.err; // the demos' option errors, as for --out x.jpg
    EXPECT_NE(r.err.find("--layout '': an empty file name"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::is_empty(dir)) << "nothing written";
}

// Class 10: compare read /dev/zero until memory ran out, blocked on a FIFO, and allocated what
// a 30-byte header claimed (2147483647² pixels: "out of memory"; 16384²: 3.2 GB for 32 s).
TEST(RoundThree, PfmInputsFollowTheInputRules) {
    const std::string dir = outDir("pfm-inputs");
    const std::string good = writePfm(dir + "good.pfm", 16, 16, 0.1f, 0.1f);
    const std::string fifo = dir + "fifo.pfm";
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    std::ofstream(dir + "huge.pfm") << "PF\n2147483647 2147483647\n-1\n";
    std::ofstream(dir + "big.pfm") << "PF\n16384 16384\n-1\n" << std::string(1000, '\0');
    // A whole 16x16 header with one row too few
    std::ofstream(dir + "short.pfm") << "PF\n16 16\n-1\n" << std::string(16 * 15 * 12, '\0');
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"/dev/zero", "not a regular file"},
        {fifo, "not a regular file"},
        {dir, "is a directory"},
        {dir + "huge.pfm", "truncated PFM"},
        {dir + "big.pfm", "truncated PFM"},
        {dir + "short.pfm", "truncated PFM"},
        {dir + "none.pfm", "not found"}};
    for (const auto& [input, why] : cases)
        for (const std::string& order : {input + " " + good, good + " " + input}) {
            auto r =
                runCommand("ulimit -v 2000000; timeout 20 " + exe + " compare cornell " + order);
            EXPECT_EQ(r.status, 1) << order << "\n" << r.err; // not 124 (timeout), not 4
            EXPECT_EQ(lines(r.err), 1u) << r.err;
            EXPECT_NE(r.err.find(why), std::string::npos) << order << "\n" << r.err;
            EXPECT_EQ(r.out, "");
        }
}

#if defined(__SANITIZE_ADDRESS__)
#define RAD_ROUND3_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RAD_ROUND3_ASAN 1
#endif
#endif
#ifndef RAD_ROUND3_ASAN // AddressSanitizer reserves more address space than the limit
// Class 3: demo twins under a memory limit died on std::bad_alloc (exit 134); step 6's
// Monte-Carlo row also on Embree's out-of-memory error, a std::runtime_error.
TEST(RoundThree, ADemoTwinOutOfMemoryExitsFour) {
    const std::string dir = outDir("demo-memory");
    for (const char* demo : {"01_form_factor", "06_hemicube_row", "11_scenes"}) {
        auto r = runCommand("ulimit -v 1500000; timeout 120 " +
                            binary(std::string(demo) + "-offscreen") + " --size 8192x8192 --out " +
                            dir + "big.png");
        EXPECT_EQ(r.status, 4) << demo << "\n" << r.err;
        const std::string last = std::string(demo) + "-offscreen: out of memory\n";
        EXPECT_TRUE(r.err.size() >= last.size() &&
                    r.err.compare(r.err.size() - last.size(), last.size(), last) == 0)
            << demo << "\n"
            << r.err;
        EXPECT_FALSE(fs::exists(dir + "big.png")) << demo;
    }
}
#endif

// Issue 28, bugs 3 and 4: one error policy (docs/DESIGN.md, "Errors: one policy"); each exit
// status of tools/radiosity.cpp's header for one kind of failure.
TEST(RoundThree, EachExitStatusMeansOneKindOfFailure) {
    const std::string dir = outDir("exit-codes");
    struct Case {
        std::string args;
        int status;
        std::string names; // a word the one line (the first, for 2) must hold
    };
    const std::vector<Case> cases = {
        {"solve cornell --quiet --size 16x16 --image " + dir + "ok.png", 0, ""},
        {"solve cornell --hemicube 3", 1, "--hemicube"},
        {"solve cornell --size 0x0", 1, "--size"},
        {"solve " + dir + "missing.obj", 1, "missing.obj"},
        {"solve cornell --hemicub 3", 2, "--hemicub"},
        {"solve", 2, "SCENE"},
        {"bogus-command", 2, ""}, // its message is class 20's, not this round's
        {"solve cornell --size", 2, "--size"},
    };
    for (const Case& c : cases) {
        auto r = runCommand(exe + " " + c.args);
        EXPECT_EQ(r.status, c.status) << c.args << "\n" << r.err;
        if (c.status == 1) {
            EXPECT_EQ(lines(r.err), 1u) << c.args << "\n" << r.err;
        }
        if (c.status == 2) {
            EXPECT_NE(r.err.find("usage: "), std::string::npos) << c.args << "\n" << r.err;
        }
        EXPECT_NE(r.err.substr(0, r.err.find('\n')).find(c.names), std::string::npos)
            << c.args << "\n"
            << r.err;
    }
    EXPECT_TRUE(fs::exists(dir + "ok.png"));
    // A demo's option values are its option errors: 2, with the usage
    auto r = runCommand(binary("01_form_factor-offscreen") + " --size 0x0 --out " + dir + "d.png");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("--size"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir + "d.png"));
}

// Class 9: the scene's warnings were printed by info only, on stdout, without the prefix.
TEST(RoundThree, SceneWarningsReachStderrFromEveryCommand) {
    const std::string dir = outDir("warnings");
    // A face without a material, a duplicate of it and a degenerate one; no emitter
    const std::string obj = dir + "w.obj";
    std::ofstream(obj) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\nf 1 2 3 4\nf 1 1 2\n";
    const std::vector<std::string> commands = {
        "solve " + obj + " --quiet --size 8x8 --image " + dir + "s.png",
        "solve " + obj + " --quiet --method hierarchical --size 8x8 --image " + dir + "h.png",
        "render " + obj + " --quiet --size 8x8 --image " + dir + "r.png",
        "pathtrace " + obj + " --quiet --size 8x8 --spp 1 --hdr " + dir + "p.pfm"};
    for (const std::string& c : commands) {
        auto r = runCommand(exe + " " + c);
        EXPECT_EQ(r.status, 0) << c << "\n" << r.err;
        EXPECT_EQ(r.out, "") << c;
        for (const char* what : {"name no material", "degenerate", "duplicate"}) {
            const std::regex line(std::string("(^|\n)radiosity: warning: [^\n]*") + what);
            EXPECT_TRUE(std::regex_search(r.err, line)) << c << ": " << what << "\n" << r.err;
        }
    }
}

// Class 12: the face-simplicity check compared every edge with every other: 20 faces of
// 10 000 vertices took 74 s in `info`. It now sweeps, and a crossing face is still refused.
TEST(RoundThree, LargeFacesAreCheckedInTimeAndACrossingOneIsRefused) {
    const std::string dir = outDir("large-faces");
    std::string text;
    const int n = 10000, faces = 20;
    for (int f = 0; f < faces; ++f) {
        std::string face = "f";
        for (int k = 0; k < n; ++k) {
            const double a = 2 * M_PI * k / n;
            text += "v " + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " " +
                    std::to_string(f) + "\n";
            face += ' ';
            face += std::to_string(f * n + k + 1);
        }
        text += face + "\n";
    }
    std::ofstream(dir + "big.obj") << text;
    const auto start = std::chrono::steady_clock::now();
    auto r = runCommand(exe + " info " + dir + "big.obj");
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_LT(seconds, 20.0) << "20 faces of 10 000 vertices took " << seconds << " s";
    // The last face with two neighbouring vertices swapped: its chords cross
    const std::string last = "f " + std::to_string(19 * n + 1);
    std::string crossed = text.substr(0, text.rfind(last));
    crossed += "f";
    for (int k = 0; k < n; ++k) {
        const int v = k == 4000 ? 4001 : k == 4001 ? 4000 : k;
        crossed += ' ';
        crossed += std::to_string(19 * n + v + 1);
    }
    std::ofstream(dir + "crossed.obj") << crossed + "\n";
    r = runCommand(exe + " info " + dir + "crossed.obj");
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(r.err.find("touches or crosses itself"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

// Class 20: each refusal names its real cause.
TEST(RoundThree, RefusalsNameTheirRealCause) {
    const std::string dir = outDir("causes");
    auto r = runCommand(exe + " bogus");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("unknown subcommand 'bogus'"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("A subcommand is required"), std::string::npos) << r.err;
    r = runCommand(exe);
    EXPECT_EQ(r.status, 2) << r.err; // no word at all: a subcommand is still missing
    // An output through /proc's entry of a descriptor that is not open
    for (const std::string& c :
         {std::string("--stats /dev/stdout >&-"), std::string("--stats /dev/fd/9 9>&-")}) {
        r = runCommand(exe + " solve two-squares --quiet --element-size 0.5 " + c);
        EXPECT_EQ(r.status, 1) << c << "\n" << r.err;
        EXPECT_NE(r.err.find("which is not open"), std::string::npos) << c << "\n" << r.err;
        EXPECT_EQ(r.err.find("cannot write in folder"), std::string::npos) << c << "\n" << r.err;
    }
    // A material defined twice: a warning with the prefix of every scene warning
    std::ofstream(dir + "m.mtl") << "newmtl lamp\nKe 1 1 1\nnewmtl lamp\nKe 2 2 2\n";
    std::ofstream(dir + "s.obj") << "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nusemtl lamp\n"
                                    "f 1 2 3\n";
    r = runCommand(exe + " solve " + dir + "s.obj --quiet --size 8x8 --image " + dir + "s.png");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(std::regex_search(
        r.err, std::regex("(^|\n)radiosity: warning: material 'lamp' is defined more than once")))
        << r.err;
}

// Class 16: names and values were copied to stderr byte for byte, a newline splitting the
// refusal. Every message is printed as one line of UTF-8, other bytes written \xHH.
TEST(RoundThree, MessagesAreOneLineOfUtf8WhateverTheNames) {
    const std::string odd = "\"$(printf 'a\\nb\\351')\"";
    const std::vector<std::string> commands = {
        "info " + odd + ".obj",
        "solve two-squares --quiet --method " + odd,
        "solve two-squares --quiet --image /no/such" + odd + "/x.png",
        "solve two-squares --quiet --" + odd,
        "compare two-squares " + odd + ".pfm " + odd + "2.pfm",
        "info cathedral:" + odd};
    for (const std::string& c : commands) {
        auto r = runCommand(exe + " " + c);
        EXPECT_TRUE(r.status == 1 || r.status == 2) << c << "\n" << r.err;
        const std::string first = r.err.substr(0, r.err.find('\n'));
        EXPECT_NE(first.find("a\\x0Ab\\xE9"), std::string::npos) << c << "\n" << r.err;
        EXPECT_EQ(r.err.find('\xE9'), std::string::npos) << c << "\n" << r.err;
        if (r.status == 1) {
            EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c;
        }
    }
}

namespace {

// The names of the hidden temporary files left in a folder.
std::vector<std::string> tempsLeftIn(const std::string& dir) {
    std::vector<std::string> left;
    for (auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().find(".tmp") != std::string::npos)
            left.push_back(e.path().filename().string());
    return left;
}

} // namespace

// Class 14: only INT, TERM, HUP and PIPE removed the staged files; a file-size limit, a timer
// or a user's signal left them.
TEST(RoundThree, EverySignalThatEndsTheRunRemovesItsTemporaries) {
    const std::string dir = outDir("signals");
    const std::string solve = exe + " solve two-squares --quiet --element-size 0.5 --size 512x512 ";
    // ulimit -f: the HDR (3 MiB) passes the limit while it is written beside its target
    auto r = runCommand("ulimit -c 0; ulimit -f 100; exec " + solve + "--image " + dir +
                        "a.png --hdr " + dir + "h.pfm");
    EXPECT_EQ(r.status, 128 + SIGXFSZ) << r.err;
    EXPECT_TRUE(tempsLeftIn(dir).empty()) << tempsLeftIn(dir).front();
    EXPECT_FALSE(fs::exists(dir + "a.png") || fs::exists(dir + "h.pfm"));
    for (int sig : {SIGUSR1, SIGALRM, SIGQUIT}) {
        // The HDR fills a FIFO that is opened but never read: the run blocks in its write,
        // after the PNG is staged beside its target
        const std::string fifo = dir + "stuck.fifo";
        fs::remove(fifo);
        ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
        const int reader = open(fifo.c_str(), O_RDWR | O_NONBLOCK);
        ASSERT_GE(reader, 0);
        const pid_t pid = fork();
        if (pid == 0) {
            const std::string c = "ulimit -c 0; exec " + solve + "--image " + dir + "a.png --hdr " +
                                  fifo + " </dev/null 2>/dev/null";
            execl("/bin/sh", "sh", "-c", c.c_str(), static_cast<char*>(nullptr));
            _exit(127);
        }
        ASSERT_GT(pid, 0);
        bool staged = false;
        for (int k = 0; k < 600 && !staged; ++k) {
            staged = !tempsLeftIn(dir).empty();
            if (!staged) usleep(50000);
        }
        EXPECT_TRUE(staged) << "no staged file appeared within 30 s";
        kill(pid, sig);
        int status = 0;
        waitpid(pid, &status, 0);
        close(reader);
        EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << sig << ": " << status;
        EXPECT_TRUE(tempsLeftIn(dir).empty()) << sig << ": " << tempsLeftIn(dir).front();
        EXPECT_FALSE(fs::exists(dir + "a.png")) << sig;
    }
}
