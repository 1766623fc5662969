// Overlay text: the font has every glyph the French and English overlays use, drawn letters are
// as tall as their size says (readable on a projector: >= 24 px at 1080p), widths scale with the
// size, and malformed UTF-8 does not crash.
#include "core/io/utf8.h"
#include "gl/text.h"
#include "shell/common/demo.h"
#include "shell/common/headless.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace rad;

TEST(Text, FontHasTheCourseCharacters) {
    const auto ctx = makeHeadlessContext(16, 16);
    TextRenderer t;
    const std::string used = "ÉÈÀÇÔéèêëàâçîïôûùœ’«»—–·×−±°²³⁻⁴θπΔΣ∑∫≈≤≥→←↑↓ᵢⱼ√∞ΓφΩ";
    EXPECT_EQ(t.missingGlyphs(used), U"");
    EXPECT_EQ(t.missingGlyphs(used, Weight::bold), U"");
}

TEST(Text, Utf8DecodesAccentsAndRejectsBadBytes) {
    EXPECT_EQ(decodeUtf8("é→θ"), std::u32string(U"é→θ"));
    EXPECT_EQ(decodeUtf8("a\xff"
                         "b"),
              std::u32string(U"a\uFFFDb"));
    EXPECT_EQ(decodeUtf8("\xc3"), std::u32string(U"\uFFFD")); // truncated sequence
}

// The overlay reads text as the rest of the suite does (core/io/utf8.h): an overlong '/' or an
// encoded surrogate is not a character, whatever its bits would decode to.
TEST(Text, Utf8RefusesOverlongAndSurrogateSequencesAsCoreDoes) {
    EXPECT_EQ(decodeUtf8("\xc0\xaf"), std::u32string(U"\uFFFD\uFFFD"));
    EXPECT_EQ(decodeUtf8("\xed\xa0\x80!"), std::u32string(U"\uFFFD\uFFFD\uFFFD!"));
    EXPECT_EQ(decodeUtf8("\xf4\x90\x80\x80").size(), 4u); // above U+10FFFF
    const std::string mixed = "a\xe2\x86\x92\xc0\xafz\xf0\x9f";
    EXPECT_EQ(decodeUtf8(mixed), decodeUtf8(sanitizeUtf8(mixed))); // one U+FFFD per bad byte
}

TEST(Text, LettersAreAsTallAsTheirSizeAndWidthsScale) {
    const int w = 200, h = 120;
    const auto ctx = makeHeadlessContext(w, h);
    TextRenderer t;
    EXPECT_NEAR(t.width("Étape 1", 48), 2 * t.width("Étape 1", 24), 1e-9);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    t.add("É", 20, 90, 48, Rgba(1, 1, 1));
    t.flush(w, h);
    Image8 img = ctx->readPixels();
    int top = h, bottom = -1;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (img.at(x, y)[0] > 128) top = std::min(top, y), bottom = std::max(bottom, y);
    // A capital with its accent spans most of the font's pixel height (ascent - descent = 48):
    // DejaVu's É is about 0.95 of the ascent, 0.74 of 48 px; its foot sits on the baseline.
    ASSERT_GE(bottom, 0) << "nothing was drawn";
    EXPECT_GE(bottom - top + 1, int(0.6 * 48));
    EXPECT_LE(bottom - top + 1, 48);
    EXPECT_NEAR(bottom, 89, 2);
}

TEST(Text, ThinGlyphsAreDrawnAtTheSmallestSize) {
    // The superscript minus of 10⁻⁴ is 3 atlas pixels high (DejaVu at the 64 px bake size), 0.94
    // screen pixels at 20 px, the smallest size at 1024x768: a quad that thin can fall between two
    // rows of pixel centres and draw nothing. At every baseline offset in tenths of a pixel, and
    // for the other thin marks the overlays use (the period, the middle dot, the hyphen), some
    // pixel must receive ink: more than 1/8 of full intensity, well above zero, well under what
    // a 20 px stroke reaches.
    const int w = 64, h = 48;
    const auto ctx = makeHeadlessContext(w, h);
    TextRenderer t;
    for (const char* mark : {"⁻", ".", "·", "-"})
        for (int tenth = 0; tenth < 10; ++tenth) {
            glClearColor(0, 0, 0, 1);
            glClear(GL_COLOR_BUFFER_BIT);
            t.add(mark, 20.3, 30 + 0.1 * tenth, 20, Rgba(1, 1, 1));
            t.flush(w, h);
            Image8 img = ctx->readPixels();
            int brightest = 0;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) brightest = std::max(brightest, int(img.at(x, y)[0]));
            EXPECT_GT(brightest, 32) << mark << " at baseline 30." << tenth;
        }
}

TEST(Text, CharactersWithoutAGlyphAreRecordedWhenDrawn) {
    // The layout test reads this record for every demo state: a CJK ideograph is not in the
    // DejaVu atlas, é is; each missing one is listed once, and the record restarts on reset.
    const auto ctx = makeHeadlessContext(16, 16);
    TextRenderer t;
    t.add("é中", 0, 10, 20, Rgba(1, 1, 1));
    t.add("中", 0, 10, 20, Rgba(1, 1, 1));
    EXPECT_EQ(t.missingDrawn(), U"中");
    t.resetSmallestDrawn();
    EXPECT_EQ(t.missingDrawn(), U"");
}

// Read from the back row (issue 24, item 10): at the smallest size the shell lets the text layer
// draw, a capital is at least 2.2 % of the screen's height, measured in pixels as drawn (rows
// with more than half the ink), at 1024x768 and 1920x1080 and at the text scales of `*`.
namespace {
struct Screen : App {
    Screen(int w, int h, double scale) { width_ = w, height_ = h, textScale_ = scale; }
};
} // namespace

TEST(TextOnScreen, CapitalsAreReadableFromTheBackRow) {
    const int w = 400, h = 200;
    const auto ctx = makeHeadlessContext(w, h);
    TextRenderer t;
    for (auto [sw, sh] : {std::pair{1024, 768}, {1920, 1080}})
        for (double scale : {1.0, 1.25, 2.0}) {
            const double size = Screen(sw, sh, scale).minTextSize();
            glClearColor(0, 0, 0, 1);
            glClear(GL_COLOR_BUFFER_BIT);
            t.add("HEIT", 10, 180, size, Rgba(1, 1, 1)); // flat-topped capitals, no overshoot
            t.flush(w, h);
            Image8 img = ctx->readPixels();
            int top = h, bottom = -1;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x)
                    if (img.at(x, y)[0] > 128) top = std::min(top, y), bottom = std::max(bottom, y);
            ASSERT_GE(bottom, 0) << "nothing was drawn";
            const int capital = bottom - top + 1;
            RecordProperty("capital_px_" + std::to_string(sh) + "_scale" +
                               std::to_string(int(100 * scale)),
                           capital); // in the XML report (--gtest_output=xml)
            EXPECT_GE(capital, 0.022 * sh * scale)
                << sw << "x" << sh << " ×" << scale << ": capitals " << capital << " px at size "
                << size;
            EXPECT_LE(capital, 0.03 * sh * scale) << "far larger than asked: not the capital";
        }
}
