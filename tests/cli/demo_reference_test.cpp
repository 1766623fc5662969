// Every demo state of tests/reference/states.txt, rendered by the offscreen twin at 960x540,
// matches its committed reference image. On failure the actual image and a diff image (the
// differing pixels in red on a dimmed copy) are written under the build's test-output folder.
//
// Tolerance (support/image_compare.h): the references come from the same program on Mesa's
// llvmpipe, so identical pixels are expected; another Mesa version may move polygon and glyph
// edges by a pixel. A pixel differs when one channel is off by more than 48 (edge antialiasing
// moves less than that between versions; a wrong colour moves more); the test fails when more
// than 0.25 % of the pixels differ (about 1300 of 518400: a wrong number in the overlay, a
// missing shape or a moved camera all exceed it; one-pixel edge shifts stay far below it). It
// also fails when the picture's brightness moves: a mean |difference| over one level in a
// channel, or a mean luminance off by more than 2 % (a picture 20 % darker stays under the
// per-pixel threshold everywhere, and fails these).
#include "core/io/image.h"
#include "support/image_compare.h"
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
    const radtest::ImageComparison c = radtest::compareImages(actual, expected);
    if (!c.pass()) {
        std::string diffPath = std::string(RAD_TEST_OUT) + "/" + s.name() + "-diff.png";
        rad::writePng(diffPath, c.diff);
        ADD_FAILURE() << s.name() << ": " << c.summary() << "\n  actual:    " << out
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
