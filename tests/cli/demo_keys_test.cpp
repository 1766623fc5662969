// The --keys string of the offscreen twins as an adversarial user types it: a key pressed at a
// setting's bound costs nothing (no recompute), nor a click on what is already chosen, a bad token
// is named by its position with a short excerpt (never the whole string), nothing after a quit key
// is accepted, a token's values are whole numbers with nothing after them, and every message is
// valid UTF-8 (keys are split by character, never by byte).
#include "core/io/image.h"
#include "support/run_command.h"

#include <gtest/gtest.h>

#include <chrono>
#include <ostream>
#include <string>

using radtest::binary;
using radtest::runCommand;

namespace {

std::string out(const std::string& name) {
    return std::string(RAD_TEST_OUT) + "/keys-" + name;
}

// `count` copies of a key token ("+", "<down>", "<click:1,2>"), expanded by the shell (a long
// --keys string without a long command).
std::string repeatedToken(const std::string& token, int count) {
    return "\"$(printf '" + token + "%.0s' $(seq 1 " + std::to_string(count) + "))\"";
}

// Strict UTF-8 (RFC 3629): no stray or missing continuation, no overlong form, no surrogate.
bool isValidUtf8(const std::string& s) {
    for (size_t i = 0; i < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        size_t n = c < 0x80                ? 1
                   : c >= 0xC2 && c < 0xE0 ? 2
                   : c >= 0xE0 && c < 0xF0 ? 3
                   : c >= 0xF0 && c < 0xF5 ? 4
                                           : 0;
        if (n == 0 || i + n > s.size()) return false;
        unsigned code = n == 1 ? c : c & (0x7F >> n);
        for (size_t k = 1; k < n; ++k) {
            const unsigned char d = static_cast<unsigned char>(s[i + k]);
            if ((d & 0xC0) != 0x80) return false;
            code = code << 6 | (d & 0x3F);
        }
        if ((n == 3 && code < 0x800) || (n == 4 && (code < 0x10000 || code > 0x10FFFF)) ||
            (code >= 0xD800 && code <= 0xDFFF))
            return false;
        i += n;
    }
    return true;
}

struct Timed {
    radtest::CommandResult result;
    double seconds;
};

Timed timedRun(const std::string& command) {
    const auto start = std::chrono::steady_clock::now();
    radtest::CommandResult r = runCommand(command);
    return {r, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

} // namespace

// Every bounded key of every demo: `presses` take the setting from its default to its bound (rays
// 4^k in step 1, its tilt and its height, the grid of step 2, the resolutions of steps 3 to 6, the
// threshold of step 10, ε of step 12); 2000 more give the same state, hence the same image, and
// may cost only the parsing of the extra keys. Before, each extra '+' recomputed at the top
// setting in steps 1, 4 and 6 (over two minutes for 2000), and step 12 solved again at its bound
// on every '+' or '-' (8 presses of '-' 24 s, 16 presses 95 s). The slack, 5 s, is several times
// what a recompute at the bound costs on a slow machine, and far below 2000 of them.
struct BoundedKey {
    const char* demo;
    const char* token;
    int presses;
};

void PrintTo(const BoundedKey& k, std::ostream* os) {
    *os << k.demo << " " << k.token;
}

class KeysAtABound : public ::testing::TestWithParam<BoundedKey> {};

TEST_P(KeysAtABound, DoNotRecompute) {
    const BoundedKey& k = GetParam();
    const std::string demo = k.demo;
    const std::string program = binary(demo + "-offscreen") + " --size 320x180 --out ";
    const std::string name = demo + "-" + std::to_string(int(k.token[0]));
    const Timed few =
        timedRun(program + out(name + "-few.png") + " --keys " + repeatedToken(k.token, k.presses));
    const Timed many = timedRun(program + out(name + "-many.png") + " --keys " +
                                repeatedToken(k.token, k.presses + 2000));
    ASSERT_EQ(few.result.status, 0) << demo << few.result.err;
    ASSERT_EQ(many.result.status, 0) << demo << many.result.err;
    EXPECT_LT(many.seconds, few.seconds + 5) << demo << " " << k.token;
    EXPECT_EQ(rad::readPng(out(name + "-few.png")).rgba, rad::readPng(out(name + "-many.png")).rgba)
        << demo << " " << k.token << ": the setting stops at its bound";
}

INSTANTIATE_TEST_SUITE_P(
    DemoKeys, KeysAtABound,
    ::testing::Values(
        BoundedKey{"01_form_factor", "+", 10}, BoundedKey{"01_form_factor", "-", 10},
        BoundedKey{"01_form_factor", "<down>", 20}, BoundedKey{"01_form_factor", "a", 10},
        BoundedKey{"01_form_factor", "z", 10}, BoundedKey{"02_hemisphere", "+", 10},
        BoundedKey{"02_hemisphere", "-", 10}, BoundedKey{"03_hemicube_cells", "+", 10},
        BoundedKey{"03_hemicube_cells", "-", 10}, BoundedKey{"04_hemicube_projection", "+", 10},
        BoundedKey{"04_hemicube_projection", "-", 10}, BoundedKey{"05_occlusion", "+", 10},
        BoundedKey{"05_occlusion", "-", 10}, BoundedKey{"06_hemicube_row", "+", 10},
        BoundedKey{"06_hemicube_row", "-", 10}, BoundedKey{"10_subdivision", "+", 10},
        BoundedKey{"10_subdivision", "-", 15}, BoundedKey{"12_hierarchical", "+", 10},
        BoundedKey{"12_hierarchical", "-", 10}),
    [](const ::testing::TestParamInfo<BoundedKey>& p) {
        std::string name = std::string(p.param.demo).substr(0, 2) + "_";
        const std::string token = p.param.token;
        name += token == "+" ? "plus" : token == "-" ? "minus" : token == "<down>" ? "down" : token;
        return "step" + name;
    });

// Clicking the patch already chosen is no work (step 6): 300 clicks on it cost no more than one
// (before, each click computed the row again: 300 clicks 15.9 s).
TEST(DemoKeys, ClickingTheChosenPatchAgainDoesNotRecompute) {
    const std::string program = binary("06_hemicube_row-offscreen") + " --size 320x180 --out ";
    const Timed once = timedRun(program + out("click-1.png") + " --keys '<click:170,120>'");
    const Timed many = timedRun(program + out("click-300.png") + " --keys " +
                                repeatedToken("<click:170,120>", 300));
    ASSERT_EQ(once.result.status, 0) << once.result.err;
    ASSERT_EQ(many.result.status, 0) << many.result.err;
    EXPECT_LT(many.seconds, once.seconds + 3);
    EXPECT_EQ(rad::readPng(out("click-1.png")).rgba, rad::readPng(out("click-300.png")).rgba);
}

// One line, a few hundred bytes at most, whatever the string's length: the fault's position in
// characters and an excerpt around it.
TEST(DemoKeys, ABadKeyIsNamedByItsPositionWithABoundedExcerpt) {
    const std::string demo = binary("01_form_factor-offscreen") + " --out " + out("x.png");
    // 50 000 '+' then a 'k' the demo does not use
    auto r = runCommand(demo + " --keys \"$(printf '%50000s' '' | tr ' ' '+')k+++\"");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("character 50001"), std::string::npos) << r.err.substr(0, 300);
    EXPECT_NE(r.err.find("'k'"), std::string::npos) << r.err.substr(0, 300);
    EXPECT_LT(r.err.size(), 400u);
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line";
}

TEST(DemoKeys, NothingIsAcceptedAfterAQuitKey) {
    const std::string demo = binary("01_form_factor-offscreen") + " --out " + out("x.png");
    for (const std::string keys : {"q+", "o<esc>o", "qk", "q<nope>"}) {
        auto r = runCommand(demo + " --keys '" + keys + "'");
        EXPECT_EQ(r.status, 2) << keys << "\n" << r.err;
        EXPECT_NE(r.err.find("character"), std::string::npos) << keys << "\n" << r.err;
    }
    // A quit key last is fine: the image is the state before it
    EXPECT_EQ(runCommand(demo + " --keys 'oq'").status, 0);
}

// Values are whole numbers, as many as the token takes, and nothing else.
TEST(DemoKeys, TokensRefuseTrailingJunk) {
    const std::string demo = binary("06_hemicube_row-offscreen") + " --out " + out("x.png");
    for (const std::string keys :
         {"<zoom:1x>", "<click:1,2,3>", "<orbit:1,2x>", "<zoom:1.5>", "<zoom: 1>", "<click:1>",
          "<left:3>", "<space:>", "<zoom:99999999999>", "<orbit:1e9,0>"}) {
        auto r = runCommand(demo + " --keys '" + keys + "'");
        EXPECT_EQ(r.status, 2) << keys << "\n" << r.err;
        EXPECT_NE(r.err.find("character 1"), std::string::npos) << keys << "\n" << r.err;
    }
    auto r = runCommand(demo + " --keys '<zoom:-3><orbit:10,-5><click:160,90><left>'");
    EXPECT_EQ(r.status, 0) << r.err;
}

// Keys are characters, not bytes: 'é' is one key (unused: one clear line quoting it whole); a
// byte that is not UTF-8 is named in \xHH form; the message is valid UTF-8 either way.
TEST(DemoKeys, MessagesAreValidUtf8) {
    const std::string demo = binary("01_form_factor-offscreen") + " --out " + out("x.png");
    struct Case {
        std::string keys, mentions;
    } cases[] = {
        {"é", "'é'"},
        {"+é+", "character 2"},
        {"$(printf 'o\\303')", "\\xC3"},      // a lone lead byte
        {"$(printf '\\351t\\351')", "\\xE9"}, // Latin-1 é
        {"$(printf '<\\303')", "never closed"},
    };
    for (const Case& c : cases) {
        auto r = runCommand(demo + " --keys \"" + c.keys + "\"");
        EXPECT_EQ(r.status, 2) << c.keys << "\n" << r.err;
        EXPECT_TRUE(isValidUtf8(r.err)) << c.keys << "\n" << r.err;
        EXPECT_NE(r.err.find(c.mentions), std::string::npos) << c.keys << "\n" << r.err;
    }
    for (const std::string args : {"--lang \"$(printf '\\303')\"", "\"$(printf -- '--\\303')\""}) {
        auto r = runCommand(demo + " " + args);
        EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
        EXPECT_TRUE(isValidUtf8(r.err)) << args << "\n" << r.err;
    }
}
