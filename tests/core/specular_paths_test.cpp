// Extended form factors (core/render/specular_paths.h) on a closed form: through a flat mirror
// of reflectance Ks, the factor from a patch to a receiver is Ks times the ordinary factor to
// the receiver's mirror image (the image method), which Lambert's exact formula integrates
// (core/formfactors/formfactor_analytic.h); the light that leaves the patch straight to a
// diffuse surface is the direct row's and not counted again, the light it sends itself through
// the mirror is counted.
#include "core/formfactors/formfactor_analytic.h"
#include "core/mesh/mesh.h"
#include "core/render/specular_paths.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace rad;

TEST(SpecularPaths, AFlatMirrorGivesKsTimesTheFactorToTheImage) {
    Scene s;
    const int white = s.addMaterial({"white", Rgb(0.5), Rgb(0)});
    Material mirror{"mirror", Rgb(0), Rgb(0)};
    mirror.specular.kind = SpecularKind::mirror;
    mirror.specular.ks = Rgb(0.8);
    const int m = s.addMaterial(mirror);
    // The shooter and the receiver side by side in the floor y = 0, facing up; a large mirror
    // at y = 1 facing down.
    auto square = [](double x0, double x1, double y, bool up) {
        std::vector<point3> l = {{x0, y, 0}, {x0, y, 1}, {x1, y, 1}, {x1, y, 0}};
        if (!up) std::reverse(l.begin(), l.end());
        return l;
    };
    s.addSurface("shooter", white, {square(0, 1, 0, true)});
    s.addSurface("receiver", white, {square(1.5, 2.5, 0, true)});
    s.addSurface("mirror", m, {{{-20, 1, -20}, {20, 1, -20}, {20, 1, 20}, {-20, 1, 20}}});
    ASSERT_GT(s.surfaces[0].polygons[0].normal.y, 0.5);
    ASSERT_LT(s.surfaces[2].polygons[0].normal.y, -0.5);
    const Mesh mesh = meshScene(s, {0, 0}); // one element per polygon
    ASSERT_EQ(mesh.elements.size(), 3u);
    SpecularPathOptions o;
    o.rays = 400000;
    SpecularPathRow rows(s, mesh, nullptr, o);
    Shooter shooter;
    shooter.polygon = s.surfaces[0].polygons[0];
    shooter.skipReceivers = {0};
    std::vector<double> row;
    rows.specularRow(shooter, row);
    // The receiver's image: the square at y = 2 facing down.
    Polygon image{square(1.5, 2.5, 2, false)};
    image.init();
    const double exact = 0.8 * areaToAreaUnoccluded(shooter.polygon, image);
    // 400 000 rays, each landing with probability p = F/Ks ~ 0.05: the standard error of the
    // estimate is Ks sqrt(p (1 - p) / n), about 0.7% of it; 4 standard errors.
    const double p = exact / 0.8, se = 0.8 * std::sqrt(p * (1 - p) / o.rays);
    EXPECT_NEAR(row[1], exact, 4 * se) << "exact " << exact;
    // The shooter sees its own image in the mirror too: that light is not skipped (a patch
    // lights itself by way of a mirror), Ks times the factor to the shooter's image.
    Polygon self{square(0, 1, 2, false)};
    self.init();
    const double selfExact = 0.8 * areaToAreaUnoccluded(shooter.polygon, self);
    const double q = selfExact / 0.8, selfSe = 0.8 * std::sqrt(q * (1 - q) / o.rays);
    EXPECT_NEAR(row[0], selfExact, 4 * selfSe) << "exact " << selfExact;
    EXPECT_EQ(row[2], 0); // the mirror is no receiver of diffuse light
}

// A patch lit unevenly shoots its light from where it is (Shooter::elementPower, given by the
// progressive solver): with all its unshot power in one of its four elements, the specular row
// is that element's factor to the receiver's mirror image, not the whole patch's. Here the
// element nearest the receiver: its factor is about 1.6 times the patch's.
TEST(SpecularPaths, RaysLeaveAPatchWhereItsUnshotPowerIs) {
    Scene s;
    const int white = s.addMaterial({"white", Rgb(0.5), Rgb(0)});
    Material mirror{"mirror", Rgb(0), Rgb(0)};
    mirror.specular.kind = SpecularKind::mirror;
    mirror.specular.ks = Rgb(0.8);
    const int m = s.addMaterial(mirror);
    auto square = [](double x0, double x1, double y, bool up) {
        std::vector<point3> l = {{x0, y, 0}, {x0, y, 1}, {x1, y, 1}, {x1, y, 0}};
        if (!up) std::reverse(l.begin(), l.end());
        return l;
    };
    s.addSurface("shooter", white, {square(0, 1, 0, true)});
    s.addSurface("receiver", white, {square(1.25, 2.25, 0, true)});
    s.addSurface("mirror", m, {{{-3, 0.25, -3}, {5, 0.25, -3}, {5, 0.25, 4}, {-3, 0.25, 4}}});
    const Mesh mesh = meshScene(s, {1, 0.5}); // the shooter: one patch of 2 x 2 elements
    const Patch* patch = nullptr;
    for (const Patch& p : mesh.patches)
        if (p.surface == 0) patch = &p;
    ASSERT_TRUE(patch);
    ASSERT_EQ(patch->elements.size(), 4u);
    // The element nearest the receiver (largest x of its centre) holds all the power.
    int hot = patch->elements[0];
    for (int e : patch->elements)
        if (mesh.elements[size_t(e)].centre.x > mesh.elements[size_t(hot)].centre.x + 1e-9 ||
            (std::abs(mesh.elements[size_t(e)].centre.x - mesh.elements[size_t(hot)].centre.x) <
                 1e-9 &&
             mesh.elements[size_t(e)].centre.z < mesh.elements[size_t(hot)].centre.z))
            hot = e;
    Shooter shooter;
    shooter.polygon = patch->polygon;
    shooter.skipReceivers = patch->elements;
    for (int e : patch->elements) shooter.elementPower.push_back(e == hot ? 2.0 : 0.0);
    SpecularPathOptions o;
    o.rays = 400000;
    SpecularPathRow rows(s, mesh, nullptr, o);
    std::vector<double> row;
    rows.specularRow(shooter, row);
    double got = 0;
    for (size_t e = 0; e < mesh.elements.size(); ++e)
        if (mesh.elements[e].surface == 1) got += row[e];
    Polygon image{square(1.25, 2.25, 0.5, false)};
    image.init();
    const double exact = 0.8 * areaToAreaUnoccluded(mesh.elementPolygon(hot), image);
    const double uniform = 0.8 * areaToAreaUnoccluded(patch->polygon, image);
    const double p = exact / 0.8, se = 0.8 * std::sqrt(p * (1 - p) / o.rays);
    EXPECT_NEAR(got, exact, 4 * se) << "exact " << exact << ", the patch uniformly " << uniform;
    std::printf("the hot element %.5f (rays %.5f), the patch uniformly %.5f\n", exact, got,
                uniform);
    EXPECT_GT(exact, 1.3 * uniform); // the test tells the two apart
}
