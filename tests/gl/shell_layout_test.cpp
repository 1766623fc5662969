// The shell's layout rule (shell/common/layout.h) on hand-made screens, and its formatting
// helpers for counts and names (App::count, App::surfaceName). Pure geometry and text: exact
// expectations, worked out by hand.
#include "shell/common/demo.h"
#include "shell/common/layout.h"

#include <gtest/gtest.h>

namespace {

using rad::Corner;
using rad::PanelRequest;
using rad::ScreenRect;

TEST(ShellLayout, APanelWithRoomGoesToItsCornerAndTheViewStaysAsItIs) {
    // A 1000 x 800 screen, the subject in the middle: a 200 x 100 panel fits at the top right
    const ScreenRect subject{300, 300, 400, 200};
    const rad::Layout l = rad::layOut(1000, 800, 20, 10, subject, {{"plot", 200, 100}});
    ASSERT_EQ(l.panels.size(), 1u);
    EXPECT_DOUBLE_EQ(l.panels[0].rect.x, 1000 - 20 - 200);
    EXPECT_DOUBLE_EQ(l.panels[0].rect.y, 20);
    EXPECT_DOUBLE_EQ(l.panels[0].scale, 1);
    EXPECT_TRUE(l.framing.identity());
    EXPECT_DOUBLE_EQ(l.subject.x, 300);
    EXPECT_DOUBLE_EQ(l.subject.w, 400);
}

// A panel with no room left even at its smallest scale (text ×2 on a small screen) is left out:
// scale 0, no rectangle, never drawn over the panels placed before it.
TEST(ShellLayout, APanelWithNoRoomLeftIsLeftOutNotStacked) {
    const ScreenRect subject{300, 300, 400, 200};
    // A text panel across the whole top: 960 x 260 between the 20 px margins; a 900 x 900 plot
    // fits nowhere else, even at 0.6 (540 x 540, under the text 800 - 20 - 290 = 490 px are left)
    const PanelRequest text{"text", 960, 260, {Corner::topLeft}, 1};
    const rad::Layout l = rad::layOut(1000, 800, 20, 10, subject, {text, {"plot", 900, 900}});
    ASSERT_EQ(l.panels.size(), 2u);
    EXPECT_TRUE(l.panels[0].shown());
    EXPECT_FALSE(l.panels[1].shown());
    EXPECT_TRUE(l.panels[1].rect.empty());
    EXPECT_FALSE(l.panels[1].rect.intersects(l.panels[0].rect));
    EXPECT_FALSE(l.subject.intersects(l.panels[0].rect));
}

TEST(ShellLayout, ASubjectUnderAFixedPanelIsMovedOrShrunkClearOfIt) {
    // The subject fills the screen's left half; a text panel pinned to the top left covers it.
    const ScreenRect subject{0, 0, 500, 800};
    PanelRequest text{"text", 400, 300, {Corner::topLeft}, 1};
    const rad::Layout l = rad::layOut(1000, 800, 20, 10, subject, {text});
    ASSERT_EQ(l.panels.size(), 1u);
    EXPECT_DOUBLE_EQ(l.panels[0].rect.x, 20);
    EXPECT_FALSE(l.subject.intersects(l.panels[0].rect));
    // The largest clear rectangle is right of the panel: x from 430 (20 + 400 + the 10 px gap)
    // to 1000, the full height: the subject keeps its size (scale 1) and moves right.
    EXPECT_DOUBLE_EQ(l.framing.scale, 1);
    EXPECT_GE(l.subject.x, 430 - 1e-9);
    EXPECT_LE(l.subject.right(), 1000 + 1e-9);
}

TEST(ShellLayout, EveryPanelAvoidsTheSubjectAndTheOthersOnAThreeByFourScreen) {
    const ScreenRect subject{200, 150, 600, 500};
    const std::vector<PanelRequest> requests{
        {"text", 700, 180, {Corner::topLeft}, 1},
        {"hint", 500, 30, {Corner::bottomLeft}, 1},
        {"plot", 450, 280},
        {"legend", 160, 450},
    };
    const rad::Layout l = rad::layOut(1024, 768, 13, 6, subject, requests);
    ASSERT_EQ(l.panels.size(), requests.size());
    for (size_t a = 0; a < l.panels.size(); ++a) {
        EXPECT_FALSE(l.panels[a].rect.intersects(l.subject)) << l.panels[a].name;
        for (size_t b = a + 1; b < l.panels.size(); ++b)
            EXPECT_FALSE(l.panels[a].rect.intersects(l.panels[b].rect))
                << l.panels[a].name << " and " << l.panels[b].name;
        EXPECT_GE(l.panels[a].rect.x, 13 - 1e-9);
        EXPECT_LE(l.panels[a].rect.right(), 1024 - 13 + 1e-9);
    }
    EXPECT_GT(l.framing.scale, 0.3); // the subject shrinks, not to nothing
}

TEST(ShellLayout, RectanglesThatTouchDoNotIntersect) {
    EXPECT_FALSE((ScreenRect{0, 0, 10, 10}).intersects({10, 0, 5, 5}));
    EXPECT_TRUE((ScreenRect{0, 0, 10, 10}).intersects({9.5, 9.5, 5, 5}));
    EXPECT_FALSE((ScreenRect{0, 0, 0, 10}).intersects({0, 0, 5, 5})); // empty
}

class TestApp : public rad::App {
  public:
    explicit TestApp(rad::Language l) { language_ = l; }
};

TEST(ShellFormat, CountsGroupTheirThousandsByLanguage) {
    TestApp fr(rad::Language::fr), en(rad::Language::en);
    EXPECT_EQ(en.count(1048576), "1,048,576");
    EXPECT_EQ(fr.count(1048576), "1\u202f048\u202f576");
    EXPECT_EQ(en.count(999), "999");
    EXPECT_EQ(en.count(1000), "1,000");
    EXPECT_EQ(en.count(0), "0");
    EXPECT_EQ(en.count(-12345), "−12,345");
}

TEST(ShellFormat, BuiltInNamesAreTranslated) {
    TestApp fr(rad::Language::fr), en(rad::Language::en);
    EXPECT_EQ(fr.surfaceName("floor"), "sol");
    EXPECT_EQ(fr.surfaceName("left_wall"), "mur gauche");
    EXPECT_EQ(en.surfaceName("left_wall"), "left wall");
    EXPECT_EQ(fr.surfaceName("cathedral:6"), "cathédrale:6");
    EXPECT_EQ(en.surfaceName("cathedral:6"), "cathedral:6");
    EXPECT_EQ(fr.surfaceName("my_own_wall"), "my_own_wall"); // a scene's own name stays
}

} // namespace
