// The item-buffer hemicube against exact point values (docs/ANALYTIC.md §1, §4.2), its rules (the
// shooter is not drawn, back faces occlude but receive nothing, ids are exact) and closure.
#include "gl/hemicube_renderer.h"

#include "core/base/error.h"
#include "core/formfactors/formfactor_analytic.h"
#include "core/formfactors/lambert.h"
#include "core/mesh/mesh.h"
#include "core/scene/builtin_scenes.h"
#include "shell/common/headless.h"
#include "support/polygon.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

using namespace rad;

namespace {
using radtest::polygon;

HemicubeSettings at(int R) {
    HemicubeSettings s;
    s.resolution = R;
    return s;
}

// F from a point to receiver 0 by the hemicube.
double hemicubeValue(HemicubeRenderer& r, const point3& p, const vec3& n, int receiver = 0) {
    r.render(p, n);
    std::vector<double> row(r.receiverCount(), 0.0);
    r.addRow(1.0, row);
    return row[size_t(receiver)];
}

// The configurations of docs/ANALYTIC.md §1: parallel (centred and corner), perpendicular, tilted.
struct Config {
    const char* name;
    point3 p;
    vec3 n;
    Polygon target; // its front faces p
};

std::vector<Config> configs() {
    return {
        // Off the cell grid (an outline on cell edges would be exact; see the next test).
        {"parallel",
         {0, 0, 0},
         {0, 0, 1},
         polygon({{-0.437, -0.291, 1}, {-0.437, 0.709, 1}, {0.563, 0.709, 1}, {0.563, -0.291, 1}})},
        {"parallel wide",
         {0.05, -0.17, 0},
         {0, 0, 1},
         polygon({{0, 0, 1.3}, {0, 1, 1.3}, {2, 1, 1.3}, {2, 0, 1.3}})},
        {"perpendicular",
         {0, 0, 0},
         {0, 0, 1},
         polygon({{-0.7, 2, 0}, {0.9, 2, 0}, {0.9, 2, 1.3}, {-0.7, 2, 1.3}})},
        {"tilted",
         {0, 0, 0},
         glm::normalize(vec3{0.3, -0.2, 1}),
         polygon({{-0.430537, 0.782085, 1.195071},
                  {1.000156, 0.684324, 1.646250},
                  {0.831808, -0.488803, 1.859397},
                  {-0.598884, -0.391042, 1.408219}})},
    };
}
} // namespace

// The hemicube error is the cells cut by the target's outline: it falls about as 1/R, but at
// one resolution it depends on where the outline happens to cross the cell centres (the
// "parallel wide" target reads 0.24% at R = 512 and 0.44% at R = 510). So each claim is on the
// mean error over the nine even resolutions from R - 8 to R + 8. Claims: below 0.5% near R = 256
// for these large targets (F from 0.03 to 0.24; measured 0.018% to 0.46%), and near R = 512 at
// least 4x smaller than near R = 64 (1/R gives 8x; measured 6.7x to 21x). Snapping the corners
// to 1/16 of a cell (gl/hemicube_renderer.cpp) leaves these means as they were without it
// (within 4% of their values over 21 resolutions each, measured when it was introduced).
TEST(HemicubeRenderer, ConvergesToTheExactPointValue) {
    const auto ctx = makeHeadlessContext(16, 16);
    std::vector<Config> cs = configs();
    std::vector<Polygon> targets;
    for (const Config& c : cs) targets.push_back(c.target);
    const std::array<int, 3> around = {64, 256, 512};
    double err[4][3] = {};
    for (size_t k = 0; k < around.size(); ++k) {
        for (int R = around[k] - 8; R <= around[k] + 8; R += 2) {
            // One renderer per resolution; each configuration draws only its own target.
            HemicubeRenderer r(targets, at(R));
            for (size_t t = 0; t < cs.size(); ++t) {
                HemicubeDraw only;
                only.only = {int(t)};
                r.render(cs[t].p, cs[t].n, only);
                std::vector<double> row(targets.size(), 0.0);
                r.addRow(1.0, row);
                const double exact = pointToPolygon(cs[t].p, cs[t].n, cs[t].target.vertices);
                err[t][k] += std::abs(row[t] - exact) / exact / 9;
            }
        }
    }
    for (size_t t = 0; t < cs.size(); ++t) {
        std::printf("%s: mean error near R = 64, 256, 512: %g %g %g\n", cs[t].name, err[t][0],
                    err[t][1], err[t][2]);
        EXPECT_LT(err[t][1], 0.005) << cs[t].name;
        EXPECT_LT(err[t][2], err[t][0] / 4) << cs[t].name;
    }
}

// A target whose outline runs along cell edges covers whole cells only: with the exact table the
// hemicube is then exact, up to rounding (1e-12). The unit square centred at distance 1 is one
// (its edges at +-0.5 fall on cell edges for R divisible by 4).
TEST(HemicubeRenderer, OutlineOnCellEdgesIsExactWithTheExactTable) {
    const auto ctx = makeHeadlessContext(16, 16);
    Polygon square = polygon({{-0.5, -0.5, 1}, {-0.5, 0.5, 1}, {0.5, 0.5, 1}, {0.5, -0.5, 1}});
    for (int R : {8, 64, 256}) {
        HemicubeRenderer r({square}, at(R));
        EXPECT_NEAR(hemicubeValue(r, {0, 0, 0}, {0, 0, 1}), 4 * formFactorB3(0.5, 0.5, 1), 1e-12)
            << R;
    }
}

TEST(HemicubeRenderer, CornellFloorPointSeesTheLight) {
    const auto ctx = makeHeadlessContext(16, 16);
    Scene cornell = cornellBox();
    std::vector<Polygon> receivers;
    int light = -1;
    for (auto& s : cornell.surfaces)
        for (auto& p : s.polygons) {
            if (s.name == "light") light = int(receivers.size());
            receivers.push_back(p);
        }
    ASSERT_GE(light, 0);
    HemicubeRenderer r(receivers, at(256));
    double viaWholeScene = hemicubeValue(r, {100, 0, 450}, {0, 1, 0}, light);
    EXPECT_NEAR(viaWholeScene, 0.00992636, 0.01 * 0.00992636);
    // Only the light drawn: the same cells (nothing occludes it from there).
    HemicubeDraw only;
    only.only = {light};
    r.render({100, 0, 450}, {0, 1, 0}, only);
    std::vector<double> row(receivers.size(), 0.0);
    r.addRow(1.0, row);
    EXPECT_DOUBLE_EQ(row[size_t(light)], viaWholeScene);
    for (size_t j = 0; j < row.size(); ++j)
        if (int(j) != light) {
            EXPECT_EQ(row[j], 0.0);
        }
}

// In a closed box every cell sees some element: each row sums to the table's total, 1 for the
// exact table (up to the 1e-12 of the table and of the sums) and 1 + 3.308e-5 for the
// cell-centre table at R = 128 (docs/ANALYTIC.md §2.1).
TEST(HemicubeRenderer, ClosedBoxRowsSumToTheTableTotal) {
    const auto ctx = makeHeadlessContext(16, 16);
    Mesh mesh = meshScene(furnaceCube(), {0.5, 0.25});
    for (DeltaRule rule : {DeltaRule::exact, DeltaRule::cellCentre}) {
        HemicubeSettings s = at(128);
        s.rule = rule;
        HemicubeRow row(mesh, s);
        double expected = rule == DeltaRule::exact ? 1.0 : 1.0 + 3.308e-5;
        std::vector<double> f;
        for (size_t i = 0; i < mesh.patches.size(); ++i) {
            const Patch& p = mesh.patches[i];
            row.computeRow({p.polygon, 2, p.elements, {}}, f);
            double sum = 0;
            for (double x : f) sum += x;
            EXPECT_NEAR(sum, expected, 1e-9) << "patch " << i;
            for (int e : p.elements) EXPECT_EQ(f[size_t(e)], 0.0); // the shooter is not drawn
        }
    }
}

TEST(HemicubeRenderer, BackFacesOccludeButReceiveNothing) {
    const auto ctx = makeHeadlessContext(16, 16);
    Polygon target = polygon({{-0.5, -0.5, 1}, {-0.5, 0.5, 1}, {0.5, 0.5, 1}, {0.5, -0.5, 1}});
    // A square between the point and the target, turned away from the point.
    // (turned by 30 degrees, so that its outline does not run along the cell grid; its corners
    // at 0.15 sqrt 2 / 0.5 = 0.42 < 0.5 from the axis stay inside the target's cone).
    auto turned = [](double x, double y) {
        double c = std::cos(pi / 6), s = std::sin(pi / 6);
        return point3{c * x - s * y, s * x + c * y, 0.5};
    };
    Polygon awayFacing = polygon(
        {turned(-0.15, -0.15), turned(0.15, -0.15), turned(0.15, 0.15), turned(-0.15, 0.15)});
    HemicubeRenderer r({target, awayFacing}, at(256));
    r.render({0, 0, 0}, {0, 0, 1});
    std::vector<double> row(2, 0.0);
    r.addRow(1.0, row);
    EXPECT_EQ(row[1], 0.0);
    // The target loses exactly the solid angle the occluder covers (it lies wholly inside the
    // target's): F = 4 B3(0.5, 0.5, 1) - F(occluder, seen as if it faced the point). The
    // target's outline is on cell edges (exact); the occluder's outline error at R = 256 is
    // ~0.1% of its ~0.1, i.e. ~0.1% of the difference: 1%.
    std::vector<point3> occluderFacing(awayFacing.vertices.rbegin(), awayFacing.vertices.rend());
    double occluded =
        4 * formFactorB3(0.5, 0.5, 1) - pointToPolygon({0, 0, 0}, {0, 0, 1}, occluderFacing);
    EXPECT_NEAR(row[0], occluded, 0.01 * occluded);
    // Skipping the occluder gives the target back whole.
    HemicubeDraw skip;
    skip.skip = {1};
    r.render({0, 0, 0}, {0, 0, 1}, skip);
    std::vector<double> whole(2, 0.0);
    r.addRow(1.0, whole);
    EXPECT_NEAR(whole[0], 4 * formFactorB3(0.5, 0.5, 1), 0.005 * whole[0]);
}

// The ids in the item buffer are exactly the receivers': a 300 x 300 grid of squares (90000
// receivers, ids past 16 bits) over the top face at R = 256; every cell whose centre is clear of
// a square's edge (by 5% of a square, 0.043 cells: more than the 1/32 of a cell by which the
// corners' snapping to 1/16 of a cell moves an edge) holds exactly the id of the square above
// its centre.
TEST(HemicubeRenderer, IdsAreExactBeyond16Bits) {
    const auto ctx = makeHeadlessContext(16, 16);
    const int n = 300;
    std::vector<Polygon> squares;
    for (int iy = 0; iy < n; ++iy)
        for (int ix = 0; ix < n; ++ix) {
            double x0 = -1 + 2.0 * ix / n, x1 = -1 + 2.0 * (ix + 1) / n;
            double y0 = -1 + 2.0 * iy / n, y1 = -1 + 2.0 * (iy + 1) / n;
            squares.push_back(polygon({{x0, y0, 1}, {x0, y1, 1}, {x1, y1, 1}, {x1, y0, 1}}));
        }
    HemicubeRenderer r(squares, at(256));
    r.render({0, 0, 0}, {0, 0, 1});
    const Hemicube& h = r.hemicube();
    std::vector<uint32_t> top = r.faceItems(HemicubeFace::top);
    int checked = 0, high = 0;
    for (int j = 0; j < 256; ++j)
        for (int i = 0; i < 256; ++i) {
            vec3 c = h.cellDirection(HemicubeFace::top, i + 0.5, j + 0.5);
            double gx = (c.x + 1) / 2 * n, gy = (c.y + 1) / 2 * n;
            auto clear = [](double g) { return std::abs(g - std::round(g)) > 0.05; };
            if (!clear(gx) || !clear(gy)) continue;
            uint32_t expected = uint32_t(int(gy) * n + int(gx)) + 1;
            ASSERT_EQ(top[size_t(j * 256 + i)], expected) << i << " " << j;
            ++checked;
            high += expected > 65536;
        }
    EXPECT_GT(checked, 20000);
    EXPECT_GT(high, 1000);
    EXPECT_THROW(checkItemIdCapacity(size_t(0xFFFFFFFFu)), InputError);
    EXPECT_NO_THROW(checkItemIdCapacity(size_t(0xFFFFFFFEu)));
}

TEST(HemicubeRenderer, RejectsBadResolutionsAndRotationIsSeeded) {
    const auto ctx = makeHeadlessContext(16, 16);
    Polygon target = polygon({{-0.5, -0.5, 1}, {-0.5, 0.5, 1}, {0.5, 0.5, 1}, {0.5, -0.5, 1}});
    for (int R : {0, 3, -2, HemicubeSettings::maxResolution + 2})
        EXPECT_THROW(HemicubeRenderer({target}, at(R)), InputError);
    HemicubeSettings s = at(128);
    s.randomRotation = true;
    s.seed = 7;
    HemicubeRenderer a({target}, s), b({target}, s);
    double fa = hemicubeValue(a, {0, 0, 0}, {0, 0, 1}), fb = hemicubeValue(b, {0, 0, 0}, {0, 0, 1});
    EXPECT_EQ(fa, fb); // same seed, same turns, same ids
    EXPECT_NEAR(fa, 0.2394564705, 0.01 * 0.2394564705);
    EXPECT_NEAR(glm::dot(a.lastFrame().n, vec3{0, 0, 1}), 1, 1e-15);
}

// Adjacent elements (the near plane must not cut them): the floor element next to the wall of
// perpendicular-squares, meshed into 0.125 elements, sees the wall's 64 elements; their sum is
// the exact point value to the whole wall (Lambert) within the outline error, 0.5% at R = 256.
// The elements of one surface share edges exactly, so no cell falls between them.
TEST(HemicubeRenderer, AdjacentElementsAreSeenWhole) {
    const auto ctx = makeHeadlessContext(16, 16);
    Scene scene = perpendicularSquares();
    Mesh mesh = meshScene(scene, {0.125, 0.125});
    HemicubeRenderer r(mesh, at(256));
    const Polygon& wall = scene.surfaces[1].polygons[0];
    int tested = 0;
    for (size_t e = 0; e < mesh.elements.size(); ++e) {
        const Element& el = mesh.elements[e];
        if (el.surface != 0 || el.centre.y > 0.125) continue; // floor elements along the wall
        HemicubeDraw d;
        d.skip = {int(e)};
        r.render(el.centre, el.normal, d);
        std::vector<double> row(mesh.elements.size(), 0.0);
        r.addRow(1.0, row);
        double toWall = 0;
        for (size_t j = 0; j < row.size(); ++j)
            if (mesh.elements[j].surface == 1) toWall += row[j];
        double exact = pointToPolygon(el.centre, el.normal, wall.vertices);
        EXPECT_NEAR(toWall, exact, 0.005 * exact) << "element " << e;
        ++tested;
    }
    EXPECT_EQ(tested, 8);
}
