// Extended form factors (core/render/specular_paths.h) on a closed form: through a flat mirror
// of reflectance Ks, the factor from a patch to a receiver is Ks times the ordinary factor to
// the receiver's mirror image (the image method), which Lambert's exact formula integrates
// (core/formfactors/formfactor_analytic.h); the light that leaves the patch straight to a
// diffuse surface is the direct row's and not counted again.
#include "core/formfactors/formfactor_analytic.h"
#include "core/mesh/mesh.h"
#include "core/render/specular_paths.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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
    EXPECT_EQ(row[0], 0); // the shooter's own element: skipped
    EXPECT_EQ(row[2], 0); // the mirror is no receiver of diffuse light
}
