// RAD_CHECK (core/base/check.h) runs in every build, this Release one included: a broken
// invariant names its file, line and condition and aborts.
#include "core/base/check.h"

#include <gtest/gtest.h>

namespace {
int checkedHalf(int n) {
    RAD_CHECK(n % 2 == 0, "an even number");
    return n / 2;
}
} // namespace

TEST(Check, PassesSilentlyWhenTheConditionHolds) {
    EXPECT_EQ(checkedHalf(4), 2);
}

TEST(CheckDeathTest, AbortsWithFileLineAndCondition) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_DEATH(checkedHalf(3),
                 "check_test.cpp:[0-9]+: check failed: n % 2 == 0 \\(an even number\\)");
}
