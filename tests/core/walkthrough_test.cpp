// The walkthrough moves (core/display/walkthrough.h): claims of plain geometry, exact up to
// rounding.
#include "core/display/walkthrough.h"

#include <gtest/gtest.h>

using namespace rad;

namespace {

constexpr double eps = 1e-12; // a few ulps of values of order 10

Camera tilted() {
    return Camera{{1, 2, 3}, {4, 1, -1}, {0, 1, 0}, 45};
} // looking down a little

TEST(Walkthrough, WalkStepsHorizontallyAndKeepsTheView) {
    Camera c = tilted(), before = c;
    walk(c, 2.5);
    vec3 step = c.eye - before.eye;
    EXPECT_NEAR(step.y, 0, eps);              // never climbs
    EXPECT_NEAR(glm::length(step), 2.5, eps); // the distance asked
    EXPECT_NEAR(glm::length((c.target - c.eye) - (before.target - before.eye)), 0, eps);
    // along the horizontal part of the view direction (3, -1, -4) -> (3, 0, -4) / 5
    EXPECT_NEAR(step.x, 2.5 * 0.6, eps);
    EXPECT_NEAR(step.z, -2.5 * 0.8, eps);
}

TEST(Walkthrough, TurnRotatesTheViewAboutTheEye) {
    Camera c = tilted(), before = c;
    turn(c, pi / 2); // a quarter turn to the left about +y
    EXPECT_EQ(c.eye, before.eye);
    vec3 d0 = before.target - before.eye, d1 = c.target - c.eye;
    EXPECT_NEAR(glm::length(d1), glm::length(d0), eps);
    EXPECT_NEAR(d1.y, d0.y, eps); // the height of the view is kept
    // The camera's right is forward x up = (4, 0, 3); a quarter turn left takes the horizontal
    // part (3, 0, -4) of the view to minus that: (-4, 0, -3).
    EXPECT_NEAR(d1.x, -4, eps);
    EXPECT_NEAR(d1.z, -3, eps);
}

TEST(Walkthrough, RiseMovesEyeAndTargetAlongUp) {
    Camera c = tilted(), before = c;
    rise(c, -0.5);
    EXPECT_NEAR(glm::length(c.eye - (before.eye + vec3(0, -0.5, 0))), 0, eps);
    EXPECT_NEAR(glm::length(c.target - (before.target + vec3(0, -0.5, 0))), 0, eps);
}

} // namespace
