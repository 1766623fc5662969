// Reliability, run as a user would: the same command gives the same bytes; bad scene files and
// unwritable outputs get one clear message and a non-zero exit from every program, and leave no
// file (whole or partial) behind.
#include "support/run_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

using namespace radtest;
namespace fs = std::filesystem;

namespace {
const std::string exe = binary("radiosity");

std::string outDir(const std::string& name) {
    fs::path d = fs::path(RAD_TEST_OUT) / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d.string() + "/";
}

// The JSON text with every "seconds" object blanked: timings are the only thing allowed to move.
std::string withoutTimings(std::string json) {
    return std::regex_replace(json, std::regex("\"seconds\"\\s*:\\s*\\{[^}]*\\}"),
                              "\"seconds\":{}");
}
} // namespace

TEST(Reproducible, SolveCornellTwiceGivesIdenticalFiles) {
    std::string out[2] = {outDir("repro-a"), outDir("repro-b")};
    for (auto& o : out) {
        auto r = runCommand(exe + " solve cornell --quiet --element-size 70 --size 96x96 --image " +
                            o + "c.png --hdr " + o + "c.pfm --export " + o + "c.ply --stats " + o +
                            "c.json");
        ASSERT_EQ(r.status, 0) << r.err;
    }
    for (const char* f : {"c.png", "c.pfm", "c.ply"}) {
        std::string a = slurp(out[0] + f), b = slurp(out[1] + f);
        EXPECT_FALSE(a.empty()) << f;
        EXPECT_TRUE(a == b) << f << " differs between two identical runs";
    }
    std::string ja = slurp(out[0] + "c.json"), jb = slurp(out[1] + "c.json");
    ASSERT_NE(ja.find("\"seconds\""), std::string::npos);
    EXPECT_EQ(withoutTimings(ja), withoutTimings(jb));
}

TEST(Reproducible, ADemoTwiceGivesIdenticalImages) {
    std::string o = outDir("repro-demo");
    for (const char* name : {"a.png", "b.png"}) {
        auto r = runCommand(binary("09_progressive-offscreen") +
                            " --size 320x180 --keys tt --out " + o + name);
        ASSERT_EQ(r.status, 0) << r.err;
    }
    std::string a = slurp(o + "a.png");
    EXPECT_FALSE(a.empty());
    EXPECT_TRUE(a == slurp(o + "b.png"));
}

TEST(BadInput, EveryCommandNamesTheBadSceneFile) {
    std::string o = outDir("bad-scenes");
    std::string garbage =
        writeTestFile("bad-scenes/garbage.obj", std::string("\x7f"
                                                            "ELF\x02\x01\x01\0\0\0",
                                                            10));
    std::string truncated =
        writeTestFile("bad-scenes/truncated.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2");
    std::string rhoObj = writeTestFile(
        "bad-scenes/rho.obj", "mtllib rho.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nusemtl w\nf 1 2 3\n");
    writeTestFile("bad-scenes/rho.mtl", "newmtl w\nKd 0.5 1.0 0.5\n");
    std::string noMtl = writeTestFile("bad-scenes/nomtl.obj",
                                      "mtllib missing.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n");
    struct Case {
        std::string scene, fragment;
    } cases[] = {
        {o + "does-not-exist.obj", "does-not-exist.obj"},
        {o, "directory"},
        {garbage, "garbage.obj:1"},
        {truncated, "truncated.obj:4"},
        {rhoObj, "rho.mtl:2"},
        {noMtl, "missing.mtl"},
    };
    for (const char* command : {" info ", " formfactors ", " solve --quiet "}) {
        for (auto& c : cases) {
            auto r = runCommand(exe + command + "'" + c.scene + "'");
            EXPECT_EQ(r.status, 1) << command << c.scene << ": " << r.err;
            EXPECT_NE(r.err.find(c.fragment), std::string::npos)
                << command << c.scene << ": " << r.err;
            EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1)
                << command << c.scene << ": " << r.err;
        }
    }
}

TEST(BadInput, OutputIntoAMissingFolderFailsAndLeavesNothing) {
    std::string o = outDir("bad-outputs");
    for (const char* option : {"--image", "--hdr", "--stats", "--export"}) {
        std::string target = o + "no-such-folder/out.file";
        auto r = runCommand(exe + " solve two-squares --quiet --element-size 0.5 " + option + " " +
                            target);
        EXPECT_NE(r.status, 0) << option;
        EXPECT_NE(r.err.find("no-such-folder"), std::string::npos) << option << ": " << r.err;
        EXPECT_FALSE(fs::exists(o + "no-such-folder")) << option;
    }
    // A folder that exists but cannot be written (skipped as root, who may write anywhere).
    fs::create_directories(o + "read-only");
    fs::permissions(o + "read-only", fs::perms::owner_read | fs::perms::owner_exec);
    if (geteuid() != 0) {
        auto r = runCommand(exe + " solve two-squares --quiet --image " + o + "read-only/x.png");
        EXPECT_NE(r.status, 0);
        EXPECT_NE(r.err.find("read-only"), std::string::npos) << r.err;
    }
    fs::permissions(o + "read-only", fs::perms::owner_all);
    // No temporary file is ever left beside the outputs.
    auto r = runCommand(exe + " solve two-squares --quiet --element-size 0.5 --image " + o +
                        "ok.png --stats " + o + "ok.json");
    ASSERT_EQ(r.status, 0) << r.err;
    for (auto& e : fs::directory_iterator(o))
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(BadInput, OffscreenDemoNamesABadOutputOrSize) {
    auto r = runCommand(binary("01_form_factor-offscreen") + " --out /no/such/folder/x.png");
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(r.err.find("/no/such/folder"), std::string::npos) << r.err;
    auto s = runCommand(binary("01_form_factor-offscreen") + " --size 0x0 --out " +
                        std::string(RAD_TEST_OUT) + "/x.png");
    EXPECT_NE(s.status, 0);
    EXPECT_NE(s.err.find("--size"), std::string::npos) << s.err;
}
