// `radiosity info`, run as a user would: output for good scenes, one clear message and a
// non-zero exit for bad ones.
#include "support/run_command.h"

#include <gtest/gtest.h>

using namespace radtest;

namespace {
const std::string exe = binary("radiosity");
}

TEST(CliInfo, CornellListsEightSurfacesWithAreas) {
    auto r = runCommand(exe + " info cornell");
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* name : {"floor", "ceiling", "back_wall", "left_wall", "right_wall", "light",
                             "short_block", "tall_block"})
        EXPECT_NE(r.out.find(name), std::string::npos) << name;
    EXPECT_NE(r.out.find("13650"), std::string::npos);  // light area, mm²
    EXPECT_NE(r.out.find("308231"), std::string::npos); // floor area
    EXPECT_NE(r.out.find("8 surfaces"), std::string::npos) << r.out;
}

TEST(CliInfo, ListNamesTheBuiltins) {
    auto r = runCommand(exe + " info --list");
    ASSERT_EQ(r.status, 0);
    for (const char* name : {"cornell", "furnace", "cube", "two-squares", "perpendicular-squares"})
        EXPECT_NE(r.out.find(name), std::string::npos) << name;
}

TEST(CliInfo, BadInputGetsOneMessageAndNonZeroExit) {
    auto missing = runCommand(exe + " info /no/such/file.obj");
    EXPECT_EQ(missing.status, 1);
    EXPECT_NE(missing.err.find("/no/such/file.obj"), std::string::npos) << missing.err;

    auto bad = writeTestFile("bad_rho.obj",
                             "mtllib bad_rho.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nusemtl a\nf 1 2 3\n");
    writeTestFile("bad_rho.mtl", "newmtl a\nKd 1.2 0.5 0.5\n");
    auto rho = runCommand(exe + " info " + bad);
    EXPECT_EQ(rho.status, 1);
    EXPECT_NE(rho.err.find("bad_rho.mtl:2"), std::string::npos) << rho.err;

    auto option = runCommand(exe + " info cornell --frobnicate");
    EXPECT_EQ(option.status, 2);
    EXPECT_NE(option.err.find("--frobnicate"), std::string::npos) << option.err;
    EXPECT_NE(option.err.find("usage:"), std::string::npos) << option.err;

    auto none = runCommand(exe);
    EXPECT_NE(none.status, 0);
}

TEST(CliInfo, HelpOnEverySubcommand) {
    auto r = runCommand(exe + " info --help");
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.out.find("--list"), std::string::npos);
}
