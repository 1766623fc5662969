// The overlay plots' ticks (core/display/axis_ticks, drawn by gl/plot): ends and middle on a
// linear axis; on a logarithmic one the powers of ten between the ends, or a round middle, never
// an odd value such as 22.6. The legend's: the decades of a log scale, even steps of a linear one.
#include "core/display/axis_ticks.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rad;

namespace {
void expectTicks(const std::vector<double>& got, const std::vector<double>& want) {
    ASSERT_EQ(got.size(), want.size());
    for (size_t k = 0; k < want.size(); ++k) EXPECT_NEAR(got[k], want[k], 1e-9 * want[k]) << k;
}
} // namespace

TEST(PlotTicks, LinearAxisHasItsEndsAndMiddle) {
    expectTicks(axisTicks(0, 10, false), {0, 5, 10});
}

TEST(PlotTicks, LogAxisTicksThePowersOfTenInside) {
    // 1 to 1000: 10 and 100 between the ends (each a third of the axis from its neighbours).
    expectTicks(axisTicks(0, 3, true), {1, 10, 100, 1000});
    expectTicks(axisTicks(-2, 0, true), {0.01, 0.1, 1});
}

TEST(PlotTicks, LogAxisWithoutAPowerOfTenGetsARoundMiddle) {
    // 3 to 8: the geometric middle 4.9 is shown as 5.
    expectTicks(axisTicks(std::log10(3.0), std::log10(8.0), true), {3, 5, 8});
    // A power of ten too close to an end is left out (the labels would overlap): 9 to 200, 10 is
    // 3 % of the axis from 9 and dropped, 100 is 22 % from 200 and kept.
    const auto t = axisTicks(std::log10(9.0), std::log10(200.0), true);
    expectTicks(t, {9, 100, 200});
    // Demo 4's hemicube resolutions, 2 to 256: 10 is 33 % of the axis from 2 and kept, not 22.6;
    // 100 is log(2.56) / log(128) = 19.4 % from 256, under a fifth, and left out (at 1024x768
    // its label touched 256's).
    expectTicks(axisTicks(std::log10(2.0), std::log10(256.0), true), {2, 10, 256});
}

TEST(ScaleTicks, ALogScaleIsLabelledAtItsDecades) {
    ColourScale s;
    s.lo = 0.05, s.hi = 200, s.log = true;
    expectTicks(scaleTicks(s, 5), {0.1, 1, 10, 100});
    // Ends on a decade are kept despite rounding (log10(1e-3) is not exactly -3).
    s.lo = 1e-3, s.hi = 1;
    expectTicks(scaleTicks(s, 5), {1e-3, 1e-2, 1e-1, 1});
    // Less than two decades inside: the ends.
    s.lo = 2, s.hi = 30;
    expectTicks(scaleTicks(s, 5), {2, 30});
}

TEST(ScaleTicks, ALinearScaleIsLabelledInEvenSteps) {
    ColourScale s;
    s.lo = 10, s.hi = 20, s.log = false;
    expectTicks(scaleTicks(s, 5), {10, 12.5, 15, 17.5, 20});
}

TEST(PlotTicks, ACountingAxisTicksWholeNumbersOnly) {
    // Sweeps 1 to 6: the ends and the whole middle 4 (3.5 rounded half away from zero), not 3.5.
    expectTicks(integerTicks(1, 6, false), {1, 4, 6});
    // One sweep shown (the plot widens the range to 0..1): both ends, the middle 0.5 rounds to 1
    // and is kept once, so no "0,50 sweeps".
    expectTicks(integerTicks(0, 1, false), {0, 1});
    // A range strictly inside [2, 3] holds no whole number: the nearest one alone.
    expectTicks(integerTicks(2.2, 2.4, false), {2});
    // A fractional range is cut to the whole numbers inside it: 0.5..9.5 -> 1, 5, 9.
    expectTicks(integerTicks(0.5, 9.5, false), {1, 5, 9});
}

TEST(PlotTicks, ACountingLogAxisRoundsItsEnds) {
    // Demo 4's resolutions 2..256 on a log axis: log10 then pow leaves 255.99999..., shown 256.
    const auto t = integerTicks(std::log10(2.0), std::log10(256.0), true);
    expectTicks(t, {2, 10, 256});
    for (double v : t) EXPECT_EQ(v, std::round(v)) << v;
}
