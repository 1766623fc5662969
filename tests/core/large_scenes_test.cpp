// The large built-in scenes (cathedral, factory): sound polygons, no coplanar overlaps, closed
// rooms whose surfaces face the light's side, sizes that grow as core/scene/large_scenes.h says,
// and emitted power equal to the window, skylight and lamp areas of their header comments.
#include "core/base/error.h"
#include "core/formfactors/lambert.h"
#include "core/geometry/ray_polygon.h"
#include "core/mesh/mesh.h"
#include "core/scene/builtin_scenes.h"
#include "core/scene/large_scenes.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

using namespace rad;

namespace {

struct Named {
    std::string arg;
    Scene scene;
};

std::vector<Named> smallScenes() {
    return {{"cathedral:1", cathedral(1)},
            {"cathedral:3", cathedral(3)},
            {"factory:1", factory(1)},
            {"factory:3", factory(3)}};
}

// Area of the intersection of two coplanar convex polygons: A clipped by every edge of B.
double overlapArea(const Polygon& a, const Polygon& b) {
    std::vector<point3> clipped = a.vertices;
    const vec3 n = b.normal;
    for (size_t k = 0; k < b.vertices.size() && clipped.size() >= 3; ++k) {
        const point3& p = b.vertices[k];
        const point3& q = b.vertices[(k + 1) % b.vertices.size()];
        clipped = clipToHalfSpace(clipped, p, glm::cross(n, q - p)); // inward of b's edge
    }
    if (clipped.size() < 3) return 0;
    return 0.5 * glm::length(newellNormal(clipped));
}

// The nearest polygon a ray meets, with the cosine between the ray and its normal.
struct Hit {
    const Polygon* polygon = nullptr;
    const Surface* surface = nullptr;
    double t = 1e300, cosine = 0;
};
Hit castRay(const Scene& s, const point3& o, const vec3& d) {
    Hit best;
    for (auto& surf : s.surfaces)
        for (auto& p : surf.polygons)
            // Edges count as inside (1 µm): a ray through a shared edge hits one of the two.
            if (auto t = rayHitsConvexPolygon(p, o, d, 1e-9, best.t, 1e-6))
                best = {&p, &surf, *t, glm::dot(d, p.normal)};
    return best;
}

// Points inside each scene's room, away from every solid.
std::vector<point3> insidePoints(const Named& n) {
    std::vector<point3> pts = {n.scene.viewCamera().eye};
    if (n.arg.rfind("cathedral", 0) == 0) {
        double length = n.scene.bounds().hi.z;
        pts.push_back({0, 10, 0.5 * length});                // the nave
        pts.push_back({9, 3, 3}), pts.push_back({-9, 8, 3}); // the aisles, mid first bay
        pts.push_back({0, 25, 1});                           // under the vault, by the west wall
    } else {
        Bounds b = n.scene.bounds();
        pts.push_back({0.5 * b.hi.x + 3, 3.8, 10}); // between machine rows, below the lamps
        pts.push_back({1, 7, 1});                   // under the first north light
    }
    return pts;
}

const Surface* find(const Scene& s, const std::string& name) {
    for (auto& surf : s.surfaces)
        if (surf.name == name) return &surf;
    return nullptr;
}

} // namespace

TEST(LargeScenes, PolygonsArePlanarConvexWithArea) {
    for (auto& [arg, s] : smallScenes()) {
        SCOPED_TRACE(arg);
        EXPECT_NO_THROW(s.validate());
        EXPECT_DOUBLE_EQ(s.metresPerUnit, 1.0);
        for (auto& surf : s.surfaces)
            for (auto& p : surf.polygons) {
                // Built from exact rectangles and arcs: any error is rounding (1e-9 m).
                EXPECT_LT(p.planarityError(), 1e-9) << surf.name;
                EXPECT_TRUE(p.isConvex()) << surf.name;
                EXPECT_GT(p.area, 1e-3) << surf.name; // the smallest piece is a 0.1 m strip
            }
    }
}

TEST(LargeScenes, OverlapDetectorSeesAnOverlap) {
    // The detector of the next test, on two unit squares shifted by half: overlap 0.5.
    Polygon a{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}},
        b{{{0.5, 0, 0}, {1.5, 0, 0}, {1.5, 1, 0}, {0.5, 1, 0}}};
    a.init(), b.init();
    EXPECT_NEAR(overlapArea(a, b), 0.5, 1e-12);
    Polygon c{{{1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}}}; // shares an edge only
    c.init();
    EXPECT_NEAR(overlapArea(a, c), 0.0, 1e-12);
}

TEST(LargeScenes, NoTwoPolygonsOverlapInOnePlane) {
    for (auto& [arg, s] : smallScenes()) {
        SCOPED_TRACE(arg);
        std::vector<std::pair<const Polygon*, const Surface*>> all;
        for (auto& surf : s.surfaces)
            for (auto& p : surf.polygons) all.push_back({&p, &surf});
        int coplanarPairs = 0;
        for (size_t i = 0; i < all.size(); ++i)
            for (size_t j = i + 1; j < all.size(); ++j) {
                const Polygon &a = *all[i].first, &b = *all[j].first;
                if (std::abs(glm::dot(a.normal, b.normal)) < 1 - 1e-9) continue;
                if (std::abs(glm::dot(b.centroid - a.centroid, a.normal)) > 1e-9) continue;
                ++coplanarPairs;
                // Polygons meeting along an edge overlap by rounding only; a real overlap is at
                // least a window's or a footprint's strip (0.1 m wide).
                EXPECT_LT(overlapArea(a, b), 1e-6)
                    << all[i].second->name << " overlaps " << all[j].second->name << " near ("
                    << a.centroid.x << ", " << a.centroid.y << ", " << a.centroid.z << ")";
            }
        EXPECT_GT(coplanarPairs, 100); // windows, skylights, footprints share planes with walls
    }
}

TEST(LargeScenes, ClosedRoomsAndEverySurfaceFacesTheRoom) {
    // Rays from points inside the room always meet a polygon (the room is closed: no light
    // escapes through a gap), and meet its front: walls, floor and roofs face inwards, the
    // closed solids (columns, machines, lamps) outwards, the area lights into the room.
    std::mt19937 rng(12345);
    std::normal_distribution<double> g;
    for (auto& n : smallScenes()) {
        SCOPED_TRACE(n.arg);
        std::set<std::string> seen;
        for (auto& o : insidePoints(n))
            for (int r = 0; r < 400; ++r) {
                vec3 d = glm::normalize(vec3{g(rng), g(rng), g(rng)});
                Hit h = castRay(n.scene, o, d);
                ASSERT_NE(h.polygon, nullptr)
                    << "a ray from (" << o.x << ", " << o.y << ", " << o.z << ") escapes";
                EXPECT_LT(h.cosine, 0) << h.surface->name << " shows its back";
                seen.insert(h.surface->name);
            }
        for (const char* name :
             {"floor", "window", "column", "vault", "skylight", "machine", "roof"})
            if (find(n.scene, name)) {
                EXPECT_TRUE(seen.count(name)) << name << " never seen";
            }
    }
}

TEST(LargeScenes, CathedralBoundaryFacesTheNave) {
    // The cathedral's room boundary is convex across the nave: a point in the nave lies in front
    // of the plane of every wall, window, roof and floor polygon.
    Scene s = cathedral(4);
    point3 nave{0, 10, 12};
    for (auto& surf : s.surfaces) {
        if (surf.name == "column" || surf.name == "arcade")
            continue; // solids between nave and aisles
        for (auto& p : surf.polygons)
            EXPECT_GT(glm::dot(nave - p.centroid, p.normal), 0) << surf.name;
    }
}

TEST(LargeScenes, CameraEyeIsInsideTheBuilding) {
    for (auto& [arg, s] : smallScenes()) {
        SCOPED_TRACE(arg);
        ASSERT_TRUE(s.camera.has_value());
        Bounds b = s.bounds();
        const point3 e = s.camera->eye;
        for (int c = 0; c < 3; ++c) {
            EXPECT_GT(e[c], b.lo[c]);
            EXPECT_LT(e[c], b.hi[c]);
        }
        // Inside, not merely within the box: straight down is the floor, straight up a ceiling.
        EXPECT_EQ(castRay(s, e, {0, -1, 0}).surface->name, "floor");
        Hit up = castRay(s, e, {0, 1, 0});
        ASSERT_NE(up.surface, nullptr);
        EXPECT_LT(up.cosine, 0);
        EXPECT_GT(glm::length(s.camera->target - e), 1.0);
    }
}

TEST(LargeScenes, SizeGrowsThePolygonCountAsDocumented) {
    // Every cathedral bay adds the same polygons (linear); the factory has spans x spans bays
    // (quadratic: constant second difference).
    auto c = [](int n) { return long(cathedral(n).polygonCount()); };
    long perBay = c(2) - c(1);
    EXPECT_GT(perBay, 0);
    EXPECT_EQ(c(3) - c(2), perBay);
    EXPECT_EQ(c(10), c(1) + 9 * perBay);
    // The factory: one lamp per bay, spans x (2 spans + 1) skylight panes, and a polygon count
    // that grows with the square of the spans (doubling them nearly quadruples it).
    for (int n : {1, 2, 5}) {
        Scene s = factory(n);
        EXPECT_EQ(find(s, "lamp")->polygons.size(), size_t(n * n));
        EXPECT_EQ(find(s, "skylight")->polygons.size(), size_t(n * (2 * n + 1)));
    }
    auto f = [](int n) { return double(factory(n).polygonCount()); };
    EXPECT_GT(f(8), 3.5 * f(4));
    EXPECT_LT(f(8), 4.0 * f(4) + 1);
    // The element range the issue asks for: a few thousand at the smallest size, a few hundred
    // thousand at the largest, with 0.5 m elements.
    EXPECT_GT(meshScene(factory(1), {0, 0.5}).elements.size(), 2000u);
    EXPECT_GT(meshScene(cathedral(1), {0, 0.5}).elements.size(), 2000u);
    EXPECT_GT(meshScene(factory(16), {0, 0.5}).elements.size(), 200000u);
}

TEST(LargeScenes, EmittedPowerIsTheLightsAreasTimesTheirEmission) {
    // From the header comments' dimensions, not from the scene: cathedral windows per bay are
    // 2 clerestory (3 x 5 m) and 2 aisle (2.4 x 5 m); the west window 5 x 8 m, the east 4 x 13 m.
    for (int bays : {1, 5}) {
        Scene s = cathedral(bays);
        double clerestory = 0, aisle = 0;
        for (auto& surf : s.surfaces)
            if (surf.name == "window")
                (s.materialOf(surf).emission.r > 50 ? clerestory : aisle) += surf.area();
        EXPECT_NEAR(clerestory, bays * 2 * 15.0, 1e-9);
        EXPECT_NEAR(aisle, bays * 2 * 12.0, 1e-9);
        EXPECT_NEAR(find(s, "west_window")->area(), 40.0, 1e-9);
        EXPECT_NEAR(find(s, "east_window")->area(), 52.0, 1e-9);
        EXPECT_GT(s.emittedPower().r, 0);
        EXPECT_GT(s.emittedPower().b, 0);
    }
    // Factory: depth 8n + 4 m holds 2n + 1 modules of 4 m, one 3.2 x 2.4 m pane each, per span;
    // one 0.6 x 0.6 m lamp per bay.
    for (int n : {1, 3}) {
        Scene s = factory(n);
        EXPECT_NEAR(find(s, "skylight")->area(), n * (2 * n + 1) * 3.2 * 2.4, 1e-9);
        EXPECT_NEAR(find(s, "lamp")->area(), n * n * 0.36, 1e-9);
        Rgb expected = find(s, "skylight")->area() * s.materialOf(*find(s, "skylight")).emission +
                       find(s, "lamp")->area() * s.materialOf(*find(s, "lamp")).emission;
        EXPECT_NEAR(s.emittedPower().g, expected.g, 1e-9 * expected.g); // nothing else emits
        EXPECT_GT(expected.g, 0);
    }
}

TEST(LargeScenes, SceneArgumentsNameTheSize) {
    EXPECT_EQ(loadSceneArgument("cathedral").polygonCount(),
              cathedral(cathedralDefaultBays).polygonCount());
    EXPECT_EQ(loadSceneArgument("cathedral:3").polygonCount(), cathedral(3).polygonCount());
    EXPECT_EQ(loadSceneArgument("factory:2").name, "factory:2");
    for (const char* bad : {"cathedral:0", "cathedral:", "cathedral:2x", "cathedral:-1",
                            "factory:21", "factory:99999999999"}) {
        try {
            loadSceneArgument(bad);
            ADD_FAILURE() << bad << " was accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
        }
    }
    EXPECT_NE(findBuiltinScene("cathedral"), nullptr);
    EXPECT_NE(findBuiltinScene("factory"), nullptr);
}
