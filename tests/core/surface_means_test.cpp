// The area-weighted mean radiosity per surface (core/mesh/surface_means.h), on a case small
// enough to work out by hand: elements of unequal areas, so the plain mean of the elements'
// values is wrong.
#include "core/mesh/surface_means.h"

#include "core/scene/scene.h"

#include <gtest/gtest.h>

using namespace rad;

TEST(SurfaceMeans, WeighsEachElementByItsArea) {
    // Surface "floor": a 1 x 1 square and a 3 x 1 rectangle beside it; surface "wall": a 2 x 2
    // square. One patch per polygon, one element per patch: elements of areas 1, 3 and 4.
    Scene scene;
    const int grey = scene.addMaterial({"grey", {0.5, 0.5, 0.5}, {0, 0, 0}});
    scene.addSurface("floor", grey,
                     {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}},
                      {{1, 0, 0}, {4, 0, 0}, {4, 1, 0}, {1, 1, 0}}});
    scene.addSurface("wall", grey, {{{0, 0, 0}, {0, 2, 0}, {0, 2, 2}, {0, 0, 2}}});
    const Mesh mesh = meshScene(scene, {0, 0});
    ASSERT_EQ(mesh.elements.size(), 3u);

    // B = (2, 1, 0) on the unit square, (6, 5, 4) on the rectangle, (7, 7, 7) on the wall
    std::vector<Radiosity> B;
    for (const Element& e : mesh.elements)
        B.push_back(e.surface == 1 ? Rgb(7.0) : e.area < 2 ? Rgb(2, 1, 0) : Rgb(6, 5, 4));

    const std::vector<double> area = surfaceAreas(mesh);
    ASSERT_EQ(area.size(), 2u);
    EXPECT_NEAR(area[0], 4.0, 1e-12);
    EXPECT_NEAR(area[1], 4.0, 1e-12);

    // Floor: (1 x 2 + 3 x 6) / 4 = 5, (1 x 1 + 3 x 5) / 4 = 4, (1 x 0 + 3 x 4) / 4 = 3 (the plain
    // mean of the two elements would give 4, 3, 2). Wall: its one element's value.
    const std::vector<Rgb> mean = surfaceMeans(mesh, B);
    ASSERT_EQ(mean.size(), 2u);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(mean[0][c], 5.0 - c, 1e-12) << "band " << c;
        EXPECT_NEAR(mean[1][c], 7.0, 1e-12) << "band " << c;
    }
}
