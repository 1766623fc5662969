// The scene model: the built-in Cornell box against the published data (docs/ANALYTIC.md §4.2),
// polygon geometry, and the closed unit cube.
#include "core/geometry/polygon.h"
#include "core/scene/builtin_scenes.h"

#include <gtest/gtest.h>

#include <map>

using namespace rad;

namespace {
const Surface& byName(const Scene& s, const std::string& name) {
    for (auto& surf : s.surfaces)
        if (surf.name == name) return surf;
    throw std::runtime_error("no surface " + name);
}
} // namespace

TEST(Polygon, UnitSquareHasAreaNormalCentroid) {
    Polygon p{{{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}}};
    p.init();
    EXPECT_DOUBLE_EQ(p.area, 2.0);
    EXPECT_DOUBLE_EQ(p.normal.z, 1.0);
    EXPECT_NEAR(p.centroid.x, 1.0, 1e-15);
    EXPECT_NEAR(p.centroid.y, 0.5, 1e-15);
    EXPECT_TRUE(p.isConvex());
}

TEST(Polygon, ConcaveLShapeIsTriangulatedKeepingArea) {
    // An L of area 3: three unit squares.
    std::vector<point3> l = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
    auto pieces = convexPieces(l, 1e-9);
    ASSERT_GT(pieces.size(), 1u);
    double area = 0;
    for (auto& p : pieces) {
        area += p.area;
        EXPECT_NEAR(p.normal.z, 1.0, 1e-12); // orientation kept
    }
    EXPECT_NEAR(area, 3.0, 1e-12);
}

TEST(CornellBox, HasTheEightNamedSurfacesWithPublishedAreas) {
    Scene s = cornellBox();
    std::map<std::string, double> areas;
    for (auto& surf : s.surfaces) areas[surf.name] = surf.area();
    ASSERT_EQ(areas.size(), 8u);
    // docs/ANALYTIC.md §4.2 areas, mm². The ceiling is published as 310 915.2 with the 13 650 light
    // overlapping it; here the light is cut out. Exact polygons: 1e-6 relative.
    EXPECT_NEAR(areas["light"], 13650.0, 1e-6);
    EXPECT_NEAR(areas["ceiling"], 310915.2 - 13650.0, 1e-6);
    EXPECT_NEAR(areas["floor"], 308231.04, 1e-6);
    EXPECT_NEAR(areas["back_wall"], 303376.64, 1e-6);
    EXPECT_NEAR(areas["right_wall"], 306888.96, 1e-6);
    EXPECT_NEAR(areas["left_wall"], 306902.0, 5.0); // non-planar: "about 306 902"; the area of two
    // triangles depends on the diagonal chosen, by a few mm² (1e-5 relative)
    EXPECT_NEAR(areas["short_block"], 27633.0 + 27344.24 + 27610.27 + 27562.41 + 27198.99, 0.05);
    EXPECT_NEAR(areas["tall_block"], 27626.5 + 54905.10 + 54688.48 + 55220.55 + 54589.82, 0.05);
}

TEST(CornellBox, NonPlanarRedWallIsSplitAndNormalsPointIn) {
    Scene s = cornellBox();
    EXPECT_EQ(byName(s, "left_wall").polygons.size(), 2u);
    for (auto& p : byName(s, "left_wall").polygons) EXPECT_LT(p.normal.x, -0.99);
    for (auto& p : byName(s, "right_wall").polygons) EXPECT_GT(p.normal.x, 0.99);
    for (auto& p : byName(s, "floor").polygons) EXPECT_GT(p.normal.y, 0.99);
    for (auto& p : byName(s, "ceiling").polygons) EXPECT_LT(p.normal.y, -0.99);
    for (auto& p : byName(s, "light").polygons) EXPECT_LT(p.normal.y, -0.99);
    for (auto& p : byName(s, "back_wall").polygons) EXPECT_LT(p.normal.z, -0.99);
    // Block faces point outwards: away from the block's centre.
    for (const char* block : {"short_block", "tall_block"}) {
        point3 c{0, 0, 0};
        int n = 0;
        for (auto& p : byName(s, block).polygons) c += p.centroid, ++n;
        c /= double(n);
        for (auto& p : byName(s, block).polygons)
            EXPECT_GT(glm::dot(p.normal, p.centroid - c), 0) << block;
    }
}

TEST(CornellBox, LightEmitsPiTimesTheRadianceAndCameraIsPublished) {
    Scene s = cornellBox();
    const Material& m = s.materialOf(byName(s, "light"));
    EXPECT_NEAR(m.emission.r, pi * 17, 1e-12);
    EXPECT_NEAR(m.emission.g, pi * 12, 1e-12);
    EXPECT_NEAR(m.emission.b, pi * 4, 1e-12);
    ASSERT_TRUE(s.camera.has_value());
    EXPECT_EQ(s.camera->eye, point3(278, 273, -800));
    EXPECT_NEAR(s.camera->fovYDegrees, 39.3076, 1e-3);
    // Emitted power = E * A of the light only.
    EXPECT_NEAR(s.emittedPower().r, pi * 17 * 13650e-6, 1e-12); // mm² -> m²
}

TEST(UnitCube, IsClosedWithInwardNormals) {
    for (Scene s : {furnaceCube(), emittingFloorCube()}) {
        ASSERT_EQ(s.surfaces.size(), 6u);
        EXPECT_NEAR(s.totalArea(), 6.0, 1e-12);
        for (auto& surf : s.surfaces)
            for (auto& p : surf.polygons)
                EXPECT_GT(glm::dot(p.normal, point3(0.5) - p.centroid), 0.49)
                    << surf.name; // faces the centre
    }
}

TEST(BuiltinScenes, EveryOneValidatesAndTwoSquaresFaceEachOther) {
    for (auto& b : builtinScenes()) EXPECT_NO_THROW(b.make().validate()) << b.name;
    Scene s = twoSquares();
    ASSERT_EQ(s.surfaces.size(), 2u);
    EXPECT_NEAR(glm::dot(s.surfaces[0].polygons[0].normal, s.surfaces[1].polygons[0].normal), -1,
                1e-15);
}
