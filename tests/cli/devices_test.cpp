// The headless provider's devices, run as a user would: `radiosity --list-devices` names what the
// build can draw on, RAD_EGL_DEVICE=N draws on the Nth EGL device, and a device the machine does
// not have is one clear line and exit 3 (no GL context), before any work.
#include "support/run_command.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

using namespace radtest;

namespace {
const std::string exe = binary("radiosity");
const bool eglBuild = std::string(RAD_HEADLESS_PROVIDER) == "egl";

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

// A small solve: it makes a context, so it meets the device choice
const std::string smallSolve = " solve cornell --element-size 300 --hemicube 16 --quiet";
} // namespace

TEST(CliDevices, ListDevicesNamesTheProviderAndExitsZero) {
    const CommandResult r = runCommand(exe + " --list-devices");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    const std::vector<std::string> out = lines(r.out);
    ASSERT_FALSE(out.empty());
    if (!eglBuild) {
        EXPECT_EQ(out.size(), 1u) << r.out;
        EXPECT_EQ(out[0].rfind("OSMesa build: one software device (", 0), 0u) << r.out;
        return;
    }
    // "EGL build: N device(s) ...", then one "  i: vendor, renderer" line per device, numbered
    // from 0 in order, then the order tried without RAD_EGL_DEVICE
    int n = -1;
    ASSERT_EQ(std::sscanf(out[0].c_str(), "EGL build: %d device", &n), 1) << r.out;
    ASSERT_EQ(out.size(), size_t(n) + 2) << r.out;
    for (int i = 0; i < n; ++i) {
        const std::string prefix = "  " + std::to_string(i) + ": ";
        EXPECT_EQ(out[size_t(i) + 1].rfind(prefix, 0), 0u) << r.out;
        EXPECT_NE(out[size_t(i) + 1].find(", "), std::string::npos) << r.out; // vendor, renderer
    }
    EXPECT_EQ(out.back().rfind("Without RAD_EGL_DEVICE", 0), 0u) << r.out;
}

TEST(CliDevices, HelpNamesListDevices) {
    const CommandResult r = runCommand(exe + " --help");
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.out.find("--list-devices"), std::string::npos) << r.out;
}

TEST(CliDevices, ListDevicesStopsBeforeASubcommandRuns) {
    const CommandResult r = runCommand(exe + " --list-devices info cornell");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out.find("surfaces"), std::string::npos) << r.out; // info's listing did not run
}

// The renderer that drew on device i (RAD_GL_INFO=1 prints it) is the one --list-devices names
// for device i: the listing and the choice agree.
TEST(CliDevices, EglDeviceNDrawsOnTheListedDevice) {
    if (!eglBuild) GTEST_SKIP() << "RAD_EGL_DEVICE applies to an EGL build";
    const std::vector<std::string> out = lines(runCommand(exe + " --list-devices").out);
    ASSERT_GE(out.size(), 2u);
    const int n = int(out.size()) - 2;
    for (int i = 0; i < n; ++i) {
        const std::string& line = out[size_t(i) + 1];
        if (line.find("no OpenGL 3.3 core context") != std::string::npos) continue;
        // "  i: vendor, renderer[ (software)]": the renderer is what follows the first ", "
        std::string renderer = line.substr(line.find(", ") + 2);
        if (const auto s = renderer.rfind(" (software)");
            s != std::string::npos && s + 11 == renderer.size())
            renderer.resize(s);
        const CommandResult r = runCommand("RAD_GL_INFO=1 RAD_EGL_DEVICE=" + std::to_string(i) +
                                           " " + exe + smallSolve);
        EXPECT_EQ(r.status, 0) << r.err;
        EXPECT_NE(r.err.find(renderer), std::string::npos) << renderer << "\n" << r.err;
        EXPECT_NE(r.err.find("EGL device " + std::to_string(i)), std::string::npos) << r.err;
    }
}

TEST(CliDevices, AnEglDeviceTheMachineLacksIsOneLineAndExit3) {
    if (!eglBuild) GTEST_SKIP() << "RAD_EGL_DEVICE applies to an EGL build";
    for (const char* bad : {"99", "-1", "1x", "gpu"}) {
        const CommandResult r =
            runCommand(std::string("RAD_EGL_DEVICE=") + bad + " " + exe + smallSolve);
        EXPECT_EQ(r.status, 3) << bad << "\n" << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_NE(r.err.find(std::string("RAD_EGL_DEVICE=") + bad + " names no device"),
                  std::string::npos)
            << r.err;
        EXPECT_NE(r.err.find("numbered from 0"), std::string::npos) << r.err;
    }
}
