// Every demo state of tests/reference/states.txt, rendered by the offscreen twin at 960x540,
// matches its committed reference image. On failure the actual image and a diff image (the
// differing pixels in red on a dimmed copy) are written under the build's test-output folder.
//
// Tolerance: the references come from the same program on Mesa's llvmpipe, so identical pixels
// are expected; another Mesa version may move polygon and glyph edges by a pixel. A pixel
// differs when one channel is off by more than 48 (edge antialiasing moves less than that
// between versions; a wrong colour moves more); the test fails when more than 0.25 % of the
// pixels differ (about 1300 of 518400: a wrong number in the overlay, a missing shape or a moved
// camera all exceed it; one-pixel edge shifts stay far below it).
#include "core/io/image.h"
#include "support/run_command.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

namespace {

struct State {
    std::string program, keys;
    int index = 0;
    std::string name() const { return program + "-" + std::to_string(index); }
};

std::vector<State> states() {
    std::vector<State> out;
    std::ifstream in(std::string(RAD_REFERENCE_DIR) + "/states.txt");
    std::map<std::string, int> count;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        size_t bar = line.find('|');
        State s{line.substr(0, bar), bar == std::string::npos ? "" : line.substr(bar + 1), 0};
        s.index = ++count[s.program];
        out.push_back(s);
    }
    return out;
}

void PrintTo(const State& s, std::ostream* os) {
    *os << s.name() << " --keys \"" << s.keys << "\"";
}

// Single quotes for the shell: the keys may hold spaces, < and >.
std::string quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

class DemoReference : public testing::TestWithParam<State> {};

TEST_P(DemoReference, MatchesTheCommittedImage) {
    const State& s = GetParam();
    std::string out = std::string(RAD_TEST_OUT) + "/" + s.name() + ".png";
    std::string ref = std::string(RAD_REFERENCE_DIR) + "/" + s.name() + ".png";
    std::string cmd = radtest::binary(s.program + "-offscreen") + " --size 960x540 --out " + out +
                      " --keys " + quoted(s.keys);
    auto r = radtest::runCommand(cmd);
    ASSERT_EQ(r.status, 0) << cmd << "\n" << r.err;
    ASSERT_TRUE(std::filesystem::exists(ref))
        << "no reference " << ref << " (scripts/update-references)";
    rad::Image8 actual = rad::readPng(out), expected = rad::readPng(ref);
    ASSERT_EQ(actual.width, expected.width);
    ASSERT_EQ(actual.height, expected.height);
    rad::Image8 diff(actual.width, actual.height);
    size_t differing = 0;
    for (int y = 0; y < actual.height; ++y)
        for (int x = 0; x < actual.width; ++x) {
            const auto *a = actual.at(x, y), *e = expected.at(x, y);
            int worst = 0;
            for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(a[c]) - int(e[c])));
            auto* d = diff.at(x, y);
            bool off = worst > 48;
            differing += off;
            d[0] = off ? 255 : std::uint8_t(e[0] / 3);
            d[1] = off ? 0 : std::uint8_t(e[1] / 3);
            d[2] = off ? 0 : std::uint8_t(e[2] / 3);
            d[3] = 255;
        }
    double fraction = double(differing) / (double(actual.width) * actual.height);
    if (fraction > 0.0025) {
        std::string diffPath = std::string(RAD_TEST_OUT) + "/" + s.name() + "-diff.png";
        rad::writePng(diffPath, diff);
        ADD_FAILURE() << s.name() << ": " << differing << " pixels differ (" << 100 * fraction
                      << " %, allowed 0.25 %)\n  actual:    " << out
                      << "\n  diff:      " << diffPath << "\n  reference: " << ref;
    }
}

INSTANTIATE_TEST_SUITE_P(States, DemoReference, testing::ValuesIn(states()),
                         [](const testing::TestParamInfo<State>& p) { // not `info`: the macro's
                             std::string n = p.param.name(); // names allow [A-Za-z0-9_] only
                             std::replace(n.begin(), n.end(), '-', '_');
                             return n;
                         });

} // namespace
