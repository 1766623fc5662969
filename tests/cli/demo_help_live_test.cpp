// What a lecturer meets pressing the keys of the help, and what a window shows while work runs
// (the offscreen twin with --check-keys and --live, shell/common/options.h):
//  - every key a demo declares does something (none is refused), none is one of the shell's keys
//    (the shell refuses to start such a demo: exit 4), and no key of the help is listed twice;
//  - the English help names its keys in English (no "espace", "Échap", "clic" left);
//  - no overlay line shows NaN or an infinity after each declared key pressed ten times from the
//    start, nor in states past the usual ranges (demo 2's patch turned away, then shown);
//  - work done in slices between frames shows its result in the frame after it ends, with no
//    key pressed (demo 1's Monte-Carlo estimate; before: "running: 0 %" until a key);
//  - Esc pressed as the work ends (demo 10's pass) stops nothing and does not quit.
#include "support/run_command.h"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using radtest::binary;
using radtest::runCommand;

namespace {

const char* const demos[] = {
    "01_form_factor", "02_hemisphere",   "03_hemicube_cells", "04_hemicube_projection",
    "05_occlusion",   "06_hemicube_row", "07_full_solve",     "08_display",
    "09_progressive", "10_subdivision",  "11_scenes",         "12_hierarchical",
    "13_two_pass"};

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

bool startsWith(const std::string& s, const std::string& prefix) {
    return s.compare(0, prefix.size(), prefix) == 0;
}

// The text an offscreen frame showed (the "line" entries of --layout).
std::vector<std::string> shownText(const std::string& demo, const std::string& keys,
                                   const std::string& extra = "") {
    const std::string layout = std::string(RAD_TEST_OUT) + "/help-live-" + demo + ".txt";
    const auto r = runCommand(binary(demo + "-offscreen") + " --size 960x540 --lang en " + extra +
                              " --keys '" + keys + "' --out " + RAD_TEST_OUT + "/help-live-" +
                              demo + ".png --layout " + layout);
    EXPECT_EQ(r.status, 0) << demo << " " << keys << "\n" << r.err;
    std::vector<std::string> out;
    for (const std::string& l : lines(radtest::slurp(layout)))
        if (startsWith(l, "line ")) out.push_back(l.substr(5));
    return out;
}

// Whether a shown line holds `what`, a line wrapped by the panel read whole again (its continued
// lines start with two spaces).
bool contains(const std::vector<std::string>& text, const std::string& what) {
    std::vector<std::string> whole;
    for (const std::string& l : text)
        if (!whole.empty() && l.rfind("  ", 0) == 0)
            whole.back().append(" ").append(l, 2, std::string::npos);
        else
            whole.push_back(l);
    for (const std::string& l : whole)
        if (l.find(what) != std::string::npos) return true;
    return false;
}

class EveryDemo : public ::testing::TestWithParam<const char*> {};

} // namespace

// One run per demo: each declared key pressed ten times (space three) from the starting state,
// the overlay read in both languages after each press; then the help's entries.
TEST_P(EveryDemo, DeclaredKeysWorkAreNotTheShellsAndShowNoNaN) {
    const std::string demo = GetParam();
    const auto r = runCommand(binary(demo + "-offscreen") + " --size 320x180 --check-keys");
    ASSERT_EQ(r.status, 0) << demo << ": " << r.err;
    std::map<std::string, std::set<std::string>> names; // language -> key names listed
    int checked = 0;
    for (const std::string& l : lines(r.out)) {
        EXPECT_FALSE(startsWith(l, "dead ")) << demo << ": " << l;
        EXPECT_FALSE(startsWith(l, "nan ")) << demo << ": " << l;
        if (startsWith(l, "keys-checked ")) checked = std::stoi(l.substr(13));
        for (const std::string lang : {"fr", "en"})
            if (startsWith(l, "help-" + lang + " ")) {
                const std::string entry = l.substr(8), keys = entry.substr(0, entry.find(" — "));
                EXPECT_TRUE(names[lang].insert(keys).second)
                    << demo << ": '" << keys << "' listed twice in the " << lang << " help";
                if (lang != "en") continue;
                std::istringstream words(keys);
                for (std::string w; words >> w;)
                    for (const char* french :
                         {"espace", "Échap", "clic", "Entrée", "glisser", "molette", "préc"}) {
                        EXPECT_NE(w, french)
                            << demo << ": a French key name in the English help: " << entry;
                    }
            }
    }
    EXPECT_GT(checked, 0) << demo << ": no key declared";
}

INSTANTIATE_TEST_SUITE_P(DemoKeys, EveryDemo, ::testing::ValuesIn(demos));

// States past the ranges the check above walks: demo 2's patch tilted past 90° (it turns its back
// to dAᵢ) and below it, then dropped onto the disk and counted on the grid; before, "estimate
// 0,000 error NaN %" and the whole disk orange. The estimate reads zero with the reason.
TEST(DemoKeys, AFaceTurnedAwayReadsZeroWithItsReason) {
    for (const std::string keys :
         {"aaaaaaaaaaa  ", "zzzzzzzzzzzzzzzzzz  ", "aaaaaaaaaaa  ++++++++"}) {
        const std::vector<std::string> text = shownText("02_hemisphere", keys);
        for (const std::string& l : text) {
            EXPECT_EQ(l.find("NaN"), std::string::npos) << keys << ": " << l;
            EXPECT_EQ(l.find("∞"), std::string::npos) << keys << ": " << l;
        }
        EXPECT_TRUE(contains(text, "F = 0")) << keys;
        EXPECT_TRUE(contains(text, "estimate 0.000")) << keys;
    }
}

// Demo 1 casts its Monte-Carlo rays in slices between frames; the slice that finishes runs in the
// frame's draw, after the text was laid out. As a window: frames while work runs, then nothing
// until a key. The result must show then: the frame after the work ends is drawn too.
TEST(DemoLive, AResultShowsWithoutAnotherKey) {
    for (const std::string keys : {"o", "o+++++"}) { // 4 096 rays (one slice), 1 048 576 (many)
        const std::vector<std::string> text = shownText("01_form_factor", keys, "--live");
        EXPECT_TRUE(contains(text, "with the occluder, Monte Carlo (")) << keys;
        EXPECT_FALSE(contains(text, "running")) << keys;
    }
}

// Demo 10: space starts a subdivision pass, worked in slices; Esc pressed just after it ends (the
// live runner draws the frames until then, then sends Esc at once) is a stop that came late: it
// says so and does not quit. Offscreen without --live, Esc with no work under way quits (the
// replay refuses a key after it).
TEST(DemoLive, EscAsTheWorkEndsDoesNotQuit) {
    const std::vector<std::string> text = shownText("10_subdivision", "<space><esc>", "--live");
    EXPECT_TRUE(contains(text, "Esc stopped nothing")) << "no message after the late Esc";
    const auto r = runCommand(binary("10_subdivision-offscreen") + " --keys '<esc>w' --out " +
                              RAD_TEST_OUT + "/help-live-esc.png");
    EXPECT_EQ(r.status, 2) << r.err;
}

// A key that starts a computation of a second or more that cannot be sliced (a hemicube at a
// fine resolution, a hierarchical solve) goes through App::work: as a window, one frame shows the
// picture as it was with a progress line, then the work runs, then its result shows. Before, the
// window froze for 1 to 6 s on the old picture with nothing said (issue 24 item 4).
TEST(DemoLive, ALongRecomputeIsAnnouncedByAFrameFirst) {
    struct Case {
        std::string demo, keys, progress, after;
    } cases[] = {
        {"02_hemisphere", "+++", "computing… grid 128 × 128", ""},
        {"04_hemicube_projection", "+++", "computing… hemicube R = 128", "R = 128"},
        {"05_occlusion", "+", "computing… hemicube R = 256", ""},
        {"06_hemicube_row", "+++", "computing… hemicube R = 512", "R = 512"},
        {"12_hierarchical", "+", "computing… ε = 4.0·10⁻⁴", "ε = 4.0·10⁻⁴"},
        {"12_hierarchical", "c", "clustering on", "clustering: on"},
    };
    for (const Case& c : cases) {
        const std::string layout = std::string(RAD_TEST_OUT) + "/work-" + c.demo + ".txt";
        const auto r = runCommand(
            binary(c.demo + "-offscreen") + " --size 960x540 --lang en --live --keys '" + c.keys +
            "' --out " + RAD_TEST_OUT + "/work-" + c.demo + ".png --layout " + layout);
        ASSERT_EQ(r.status, 0) << c.demo << "\n" << r.err;
        std::vector<std::string> seen, shown;
        for (const std::string& l : lines(radtest::slurp(layout))) {
            if (startsWith(l, "progress-seen ")) seen.push_back(l.substr(14));
            if (startsWith(l, "line ")) shown.push_back(l.substr(5));
        }
        EXPECT_TRUE(contains(seen, c.progress)) << c.demo << " " << c.keys;
        EXPECT_FALSE(contains(shown, "computing")) << c.demo << ": the work ran, the line went";
        if (!c.after.empty()) {
            EXPECT_TRUE(contains(shown, c.after)) << c.demo << " " << c.keys;
        }
    }
}

// Step 13: a click near the mirror's centre sends the ray back to the camera, out through the
// box's opening, drawn as a short stroke cut at the view's edge; a note says so (before: a stub
// with no word, issue 24 item 12). The click is placed as a window shows the frame (the mirror's
// centre at 960x540 with the back-row text sizes).
TEST(DemoKeys, AClickOnTheMirrorsCentreIsExplained) {
    const std::vector<std::string> text = shownText("13_two_pass", "<click:532,386>");
    EXPECT_TRUE(contains(text, "sends it back towards the camera"));
    EXPECT_FALSE(contains(shownText("13_two_pass", ""), "chosen ray")) << "no note before a click";
}

// The text panel and the hint keep the largest place they took on the screen, so the picture is
// framed once and does not jump when a stage, a note or a language has a shorter text (issue 24
// item 9: demo 6's picture moved by 143 px at 1024x768 on each `l`, demo 12's by 20 px on `c`).
// Run as a window: "framing-changes" counts the frames whose subject moved from the one before
// (the first frame is one). Demo 12's `c` moves it twice more, once: its first solve's progress
// line takes its place (kept from then on), and the first `c`'s longer text; the second `c`,
// whose text is shorter, none.
TEST(DemoLive, ThePictureDoesNotJumpWhenAPanelShrinks) {
    struct Case {
        std::string demo, keys;
        int changes;
    } cases[] = {{"06_hemicube_row", "lll", 1}, {"12_hierarchical", "cc", 3}};
    for (const Case& c : cases) {
        const std::string layout = std::string(RAD_TEST_OUT) + "/jump-" + c.demo + ".txt";
        const auto r =
            runCommand(binary(c.demo + "-offscreen") + " --size 1024x768 --live --keys '" + c.keys +
                       "' --out " + RAD_TEST_OUT + "/jump-" + c.demo + ".png --layout " + layout);
        ASSERT_EQ(r.status, 0) << c.demo << "\n" << r.err;
        int changes = -1;
        for (const std::string& l : lines(radtest::slurp(layout)))
            if (startsWith(l, "framing-changes ")) changes = std::stoi(l.substr(16));
        EXPECT_EQ(changes, c.changes) << c.demo << " " << c.keys;
    }
}
