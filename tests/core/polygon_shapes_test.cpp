// Demo shapes: a rectangle faces a x b and has the asked area; a segment crosses a square only
// through its inside.
#include "core/geometry/polygon_shapes.h"

#include <gtest/gtest.h>

using namespace rad;

TEST(PolygonShapes, RectangleFacesAxBWithItsArea) {
    Polygon p = makeRectangle({1, 2, 3}, {1, 0, 0}, {0, 0, 1}, 2, 0.5); // x cross z = -y
    EXPECT_NEAR(p.area, 1.0, 1e-12);
    EXPECT_NEAR(p.normal.y, -1, 1e-12);
    EXPECT_NEAR(glm::length(p.centroid - point3(1, 2, 3)), 0, 1e-12);
}

TEST(PolygonShapes, SegmentCrossesOnlyThroughTheInside) {
    Polygon sq = makeSquare({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 1); // z = 0, |x|, |y| <= 0.5
    EXPECT_TRUE(segmentCrossesPolygon({0.2, 0.1, -1}, {0.2, 0.1, 1}, sq));
    EXPECT_FALSE(segmentCrossesPolygon({0.7, 0.1, -1}, {0.7, 0.1, 1}, sq));  // beside it
    EXPECT_FALSE(segmentCrossesPolygon({0.2, 0.1, 0.5}, {0.2, 0.1, 1}, sq)); // stops short
    EXPECT_TRUE(segmentCrossesPolygon({-1, 0, -1}, {1, 0, 1}, sq)); // slanted, through the centre
}
