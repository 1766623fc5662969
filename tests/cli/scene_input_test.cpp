// Reading the scene argument as a user would: names that are not UTF-8 never reach a JSON
// output, inputs that are not regular files or are too large are refused before they are read,
// and a folder named like a built-in scene does not hide it. Bad input: one line, exit 1.
#include "core/io/utf8.h"
#include "support/run_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace radtest;
namespace fs = std::filesystem;

namespace {
const std::string exe = binary("radiosity");

std::string freshDir(const std::string& name) {
    fs::path d = fs::path(RAD_TEST_OUT) / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d.string() + "/";
}

// A unit square (and unused vertices), no MTL: small enough to solve at once.
const char* squares = "v 0 0 0\nv 1 0 0\nv 1 0 -1\nv 0 0 -1\n"
                      "v 0 1 0\nv 0 1 -1\nv 1 1 -1\nv 1 1 0\no floor\nf 1 2 3 4\n";

void expectOneLine(const CommandResult& r, const std::string& fragment) {
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
}
} // namespace

TEST(CliSceneInput, AFileNameThatIsNotUtf8GivesValidJson) {
    std::string d = freshDir("latin1-name");
    std::string obj = d + "caf\xE9.obj";
    std::ofstream(obj) << squares;
    auto r = runCommand(exe + " solve '" + obj +
                        "' --quiet --size 16x16 --element-size 0.5 --stats " + d + "s.json");
    ASSERT_EQ(r.status, 0) << r.err;
    std::string json = slurp(d + "s.json");
    EXPECT_TRUE(rad::validUtf8(json));
    EXPECT_NE(json.find("caf\xEF\xBF\xBD"), std::string::npos) << json;
    r = runCommand(exe + " formfactors '" + obj + "' --json");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(rad::validUtf8(r.out));
}

TEST(CliSceneInput, ANameThatIsNotUtf8IsRefusedAtItsLine) {
    std::string d = freshDir("latin1-object");
    std::ofstream(d + "s.obj") << "v 0 0 0\nv 1 0 0\nv 1 1 0\no caf\xE9\nf 1 2 3\n";
    expectOneLine(runCommand(exe + " solve " + d + "s.obj --quiet --stats " + d + "s.json"),
                  "s.obj:4:");
    EXPECT_FALSE(fs::exists(d + "s.json"));
}

TEST(CliSceneInput, OnlyRegularFilesAreRead) {
    expectOneLine(runCommand("timeout 20 " + exe + " info /dev/zero"), "not a regular file");
    std::string d = freshDir("special-inputs");
    ASSERT_EQ(runCommand("mkfifo " + d + "fifo.obj").status, 0);
    // No writer ever comes: the refusal must not wait for one.
    auto r = runCommand("timeout 20 " + exe + " info " + d + "fifo.obj");
    expectOneLine(r, "not a regular file");
    // A sparse 2 GiB file is refused from its size, before a byte is read.
    ASSERT_EQ(runCommand("truncate -s 2G " + d + "huge.obj").status, 0);
    r = runCommand("timeout 20 " + exe + " info " + d + "huge.obj");
    expectOneLine(r, "limit of 1.0 GiB");
    fs::remove(d + "huge.obj");
}

TEST(CliSceneInput, BuiltInNamesWinOverTheWorkingDirectory) {
    std::string d = freshDir("shadow");
    fs::create_directories(d + "cornell");
    auto r = runCommand("cd " + d + " && " + exe + " info cornell");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("cornell"), std::string::npos) << r.out;
    expectOneLine(runCommand("cd " + d + " && " + exe + " info ./cornell"),
                  "./cornell: is a directory, not a scene file");
}
