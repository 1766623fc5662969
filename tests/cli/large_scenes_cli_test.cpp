// The large built-in scenes from the command line: listed with their size syntax, loaded with
// a size, meshed with --element-size, and refused with one message for a bad size.
#include "support/run_command.h"

#include <gtest/gtest.h>

using namespace radtest;

namespace {
const std::string exe = binary("radiosity");
}

TEST(CliLargeScenes, ListShowsTheSizeSyntax) {
    auto r = runCommand(exe + " info --list");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("cathedral:BAYS"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("factory:SPANS"), std::string::npos) << r.out;
}

TEST(CliLargeScenes, InfoWithASizeAndAnElementCount) {
    auto r = runCommand(exe + " info cathedral:2 --element-size 1");
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* name :
         {"cathedral:2", "floor", "column", "window", "vault", "nave_wall", "elements"})
        EXPECT_NE(r.out.find(name), std::string::npos) << name;
    auto f = runCommand(exe + " info factory");
    ASSERT_EQ(f.status, 0) << f.err;
    for (const char* name : {"factory:4", "skylight", "machine", "lamp", "roof"})
        EXPECT_NE(f.out.find(name), std::string::npos) << name;
}

TEST(CliLargeScenes, BadSizeGetsOneMessage) {
    auto r = runCommand(exe + " info cathedral:0");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("cathedral:0"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("1 to 100"), std::string::npos) << r.err;
    auto size = runCommand(exe + " info factory --element-size -1");
    EXPECT_EQ(size.status, 1); // a bad value, as for solve (2 is a bad command line)
    EXPECT_NE(size.err.find("--element-size"), std::string::npos) << size.err;
}
