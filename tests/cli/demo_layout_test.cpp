// The overlay layout rule and the text sizes, on every demo state of tests/reference/states.txt
// at a 4:3 projector (1024x768), 1080p (1920x1080) and 21:9 (2560x1080). The offscreen twin
// writes what its shell laid out (--layout: the subject's rectangle, every overlay's rectangle,
// the framing's scale, the smallest text size drawn) and the test checks:
//  - no overlay (text panel, hint, message, plot, legend, inset) intersects the subject: the
//    rectangles' interiors are disjoint, no tolerance (the layout keeps a gap of 12 px at 1080p
//    between them, so a rounding of the printed values by 0.01 px cannot hide an overlap);
//  - nor the projected extent of what the demo's painter drew in 3D (the "drawn" box: a
//    subject declared too small is caught there; 1 px for a line's antialiased edge);
//  - every overlay lies on the screen (to 0.01 px, the printed precision);
//  - the framing keeps the subject at least half its size (else an empty corner would pass), and
//    inside the projectors' safe area, 3 % of the screen from each edge;
//  - every text is large enough for its capitals to be 2.2 % of the screen's height, read from
//    the back row (times the text scale of `*`): the size asked of the text layer is the font's
//    pixel height (ascent - descent), and a DejaVu Sans capital is 1493 of its 2384 units (the
//    font's cap height against hhea's ascent - descent); tests/gl/text_test.cpp measures the
//    capital in pixels as drawn at that size;
//  - with the text at ×2 (`*` pressed four times: ×1.25, ×1.5625, ×1.95, ×2), the first state of
//    each program at 1024x768 and 1920x1080 keeps every rule above, the shell's own text (the
//    step's panel, the hint: "text-scaled-min") twice as large (the demos' plots and legends
//    keep their size), the subject at 0.15 of its size at least (the text takes four times
//    the area);
//  - the overlay font has a glyph for every character drawn and every character the step
//    declares in either language (title, keys, hint, overlay lines): none shows as a box or a gap.
#include "support/run_command.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

namespace {

struct Case {
    std::string program, keys;
    int index = 0, width = 0, height = 0;
    double textScale = 1; // `*` pressed four times before the state's keys: 2
    std::string name() const {
        return program + "-" + std::to_string(index) + "-" + std::to_string(width) + "x" +
               std::to_string(height) + (textScale == 1 ? "" : "-text2");
    }
};

std::vector<Case> cases() {
    std::vector<Case> out;
    std::ifstream in(std::string(RAD_REFERENCE_DIR) + "/states.txt");
    std::map<std::string, int> count;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        size_t bar = line.find('|');
        Case c{line.substr(0, bar), bar == std::string::npos ? "" : line.substr(bar + 1)};
        c.index = ++count[c.program];
        for (auto [w, h] : {std::pair{1024, 768}, {1920, 1080}, {2560, 1080}}) {
            c.width = w, c.height = h;
            out.push_back(c);
        }
        if (c.index == 1)
            for (auto [w, h] : {std::pair{1024, 768}, {1920, 1080}}) {
                Case big = c;
                big.width = w, big.height = h, big.textScale = 2, big.keys = "****" + c.keys;
                out.push_back(big);
            }
    }
    return out;
}

void PrintTo(const Case& c, std::ostream* os) {
    *os << c.name() << " --keys \"" << c.keys << "\"";
}

std::string quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

struct Rect {
    std::string name;
    double x = 0, y = 0, w = 0, h = 0;
    bool intersects(const Rect& o) const {
        return x < o.x + o.w && o.x < x + w && y < o.y + o.h && o.y < y + h;
    }
};

class DemoLayout : public testing::TestWithParam<Case> {};

TEST_P(DemoLayout, NoOverlayCoversTheSubjectAndTextIsLargeEnough) {
    const Case& c = GetParam();
    const std::string base = std::string(RAD_TEST_OUT) + "/layout-" + c.name();
    const std::string cmd = radtest::binary(c.program + "-offscreen") + " --size " +
                            std::to_string(c.width) + "x" + std::to_string(c.height) + " --out " +
                            base + ".png --layout " + base + ".txt --keys " + quoted(c.keys);
    const auto r = radtest::runCommand(cmd);
    ASSERT_EQ(r.status, 0) << cmd << "\n" << r.err;
    std::istringstream report(radtest::slurp(base + ".txt"));
    bool hasSubject = false;
    Rect subject, drawn;
    bool hasDrawn = false, whole = false;
    std::vector<Rect> overlays;
    double framing = 0, textMin = -1, textScaledMin = -1;
    bool glyphReport = false;
    std::string glyphsMissing;
    int width = 0, height = 0;
    for (std::string line; std::getline(report, line);) {
        std::istringstream in(line);
        std::string kind;
        in >> kind;
        if (kind == "size") in >> width >> height;
        if (kind == "framing") in >> framing;
        if (kind == "text-min") in >> textMin;
        if (kind == "text-scaled-min") in >> textScaledMin;
        if (kind == "glyphs-missing") glyphReport = true, std::getline(in, glyphsMissing);
        if (kind == "subject") {
            std::string first;
            in >> first;
            if (first != "none") {
                hasSubject = true;
                subject.name = "subject";
                subject.x = std::stod(first);
                in >> subject.y >> subject.w >> subject.h;
            }
        }
        if (kind == "subject-is-the-view") whole = true;
        if (kind == "drawn") hasDrawn = true, in >> drawn.x >> drawn.y >> drawn.w >> drawn.h;
        if (kind == "overlay") {
            Rect o;
            in >> o.name >> o.x >> o.y >> o.w >> o.h;
            overlays.push_back(o);
        }
    }
    ASSERT_EQ(width, c.width) << "no layout report in " << base << ".txt";
    ASSERT_EQ(height, c.height);
    EXPECT_TRUE(hasSubject) << c.program << " declares no subject (Demo::subject)";
    EXPECT_FALSE(overlays.empty());
    for (const Rect& o : overlays) {
        if (hasSubject) {
            EXPECT_FALSE(o.intersects(subject))
                << "overlay '" << o.name << "' (" << o.x << ", " << o.y << ", " << o.w << " x "
                << o.h << ") covers the subject (" << subject.x << ", " << subject.y << ", "
                << subject.w << " x " << subject.h << ")";
        }
        // What the painter drew in 3D, as projected (not as declared): clear of every overlay
        // too, to a pixel (a line's antialiased edge may spill that far)
        if (hasDrawn) {
            const Rect inner{"drawn", drawn.x + 1, drawn.y + 1, drawn.w - 2, drawn.h - 2};
            EXPECT_FALSE(o.intersects(inner))
                << "overlay '" << o.name << "' (" << o.x << ", " << o.y << ", " << o.w << " x "
                << o.h << ") covers what is drawn (" << drawn.x << ", " << drawn.y << ", "
                << drawn.w << " x " << drawn.h << ")";
        }
        EXPECT_GE(o.x, -0.01) << o.name;
        EXPECT_GE(o.y, -0.01) << o.name;
        EXPECT_LE(o.x + o.w, c.width + 0.01) << o.name;
        EXPECT_LE(o.y + o.h, c.height + 0.01) << o.name;
    }
    if (hasSubject) {
        // At text ×2 the text takes four times the area: on a 4:3 screen a step's lines leave
        // its subject less than a fifth of its size (demo 12 at 1024x768: 0.19), never under
        // 0.15 (a quarter of the ×1 floor's area)
        const double least = c.textScale == 1 ? 0.5 : 0.15;
        EXPECT_GE(framing, least) << "the subject was shrunk to " << framing;
        // Inside the projectors' safe area, 3 % of the screen on each side (0.01 px: the printed
        // precision), unless it is the whole view (seen from inside)
        if (!whole) {
            EXPECT_GE(subject.x, 0.03 * c.width - 0.01) << "the subject reaches the left edge";
            EXPECT_GE(subject.y, 0.03 * c.height - 0.01) << "the subject reaches the top edge";
            EXPECT_LE(subject.x + subject.w, 0.97 * c.width + 0.01) << "... the right edge";
            EXPECT_LE(subject.y + subject.h, 0.97 * c.height + 0.01) << "... the bottom edge";
        }
    }
    EXPECT_TRUE(glyphReport) << "no glyphs-missing line in " << base << ".txt";
    EXPECT_EQ(glyphsMissing, "") << "the overlay font lacks these characters";
    const double capitalOfSize = 1493.0 / 2384.0;
    EXPECT_GE(textMin * capitalOfSize, 0.022 * c.height)
        << "smallest text " << textMin << " px at " << c.width << "x" << c.height
        << ": its capitals are " << textMin * capitalOfSize << " px";
    // The shell's own text (the step's panel, the hint) grows with `*`
    EXPECT_GE(textScaledMin * capitalOfSize, 0.022 * c.height * c.textScale)
        << "the panel's smallest text " << textScaledMin << " px at " << c.width << "x" << c.height
        << ", text ×" << c.textScale;
}

INSTANTIATE_TEST_SUITE_P(States, DemoLayout, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<Case>& p) {
                             std::string n = p.param.name();
                             std::replace(n.begin(), n.end(), '-', '_');
                             return n;
                         });

} // namespace
