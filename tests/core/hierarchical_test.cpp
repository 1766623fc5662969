// Hierarchical radiosity (core/solvers/hierarchical.h) against what is known exactly: the
// furnace (B = E / (1 - rho) on every leaf, whatever the links), the closed cube's face means
// (docs/ANALYTIC.md §5, row 3), the energy balance of a closed scene, the Cornell box against the
// independent path tracer (tests/support/path_tracer.h), and the links far below n².
#include "core/formfactors/lambert.h"
#include "core/mesh/display_mesh.h"
#include "core/mesh/surface_means.h"
#include "core/mesh/vertex_radiosity.h"
#include "core/scene/builtin_scenes.h"
#include "core/solvers/hierarchical.h"
#include "support/path_tracer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

using namespace rad;

namespace {
HierarchicalOptions tight() {
    HierarchicalOptions o;
    o.tolerance = 1e-7;
    o.maxIterations = 400;
    return o;
}
} // namespace

TEST(Hierarchical, FurnaceEveryLeafReachesEOverOneMinusRho) {
    // Every face emits 1 and reflects 0.5: B = 2 on every leaf, which needs every leaf's links
    // (on it and its ancestors) to see the whole cube once: their form factors sum to 1. Each
    // link's factor is Lambert's exact point value averaged over a few receiver points, so the
    // sum over the links of a leaf's path is 1 only up to how much the factor varies between
    // the points of the levels, which epsilon bounds only in watts: at the default epsilon the
    // leaves measure 1.91 to 2.43 (the worst are small leaves in the corners, whose coarse
    // ancestors' links were estimated at points far from them), so only 25% is asserted per
    // leaf; the area mean, where the levels' errors cancel (measured 2.011), within 1%.
    const Scene scene = furnaceCube();
    HierarchicalSolver solver(scene, tight());
    solver.solve();
    ASSERT_TRUE(solver.converged());
    const Mesh mesh = solver.leafMesh();
    const std::vector<Radiosity> B = solver.leafRadiosity();
    double sum = 0;
    for (size_t i = 0; i < B.size(); ++i) {
        EXPECT_NEAR(B[i].r, 2.0, 0.5);
        sum += B[i].r * mesh.elements[i].area;
    }
    std::printf("furnace: area mean %.4f over %zu leaves\n", sum / mesh.totalArea(), B.size());
    EXPECT_NEAR(sum / mesh.totalArea(), 2.0, 0.02);
    EXPECT_GT(solver.stats().leaves, 6u); // the oracle split the faces near their edges
}

TEST(Hierarchical, ClosedCubeConservesEnergyAtEveryLevel) {
    // Closed: absorbed = emitted at convergence, up to the factors' row sums (1%, as above).
    // Push-pull keeps power: every node's B is the area mean of its leaves, so the power
    // sum B A is the same at every level of every tree.
    const Scene scene = emittingFloorCube();
    HierarchicalSolver solver(scene, tight());
    solver.solve();
    ASSERT_TRUE(solver.converged());
    const EnergyBalance e = solver.energy();
    EXPECT_NEAR(e.emitted.r, 1.0, 1e-12);
    EXPECT_NEAR(e.absorbed.r, e.emitted.r, 0.01 * e.emitted.r);
    EXPECT_NEAR(e.unshot.r, 0.0, 1e-5); // converged to 1e-7
    for (size_t i = 0; i < solver.nodes().size(); ++i) {
        const HierarchicalNode& n = solver.nodes()[i];
        if (n.childCount == 0) continue;
        double power = 0;
        for (int c = 0; c < n.childCount; ++c) {
            const HierarchicalNode& k = solver.nodes()[size_t(n.child[size_t(c)])];
            power += k.B.r * k.poly.area;
        }
        EXPECT_NEAR(power, n.B.r * n.poly.area, 1e-12 * (1 + power)) << "node " << i;
    }
}

TEST(Hierarchical, ClosedCubeFaceMeansMatchTheTrueMeans) {
    // docs/ANALYTIC.md §5 row 3 (random walks, standard error 0.0002): floor 1.1044, ceiling
    // 0.1708, walls 0.1807-0.1813. The leaves resolve the variation across each face that the
    // one-value-per-face rows miss (row 1: floor 1.0909, ceiling 0.1817). Allowed: 1% (the
    // links' factor estimates, as in the furnace); the floor must also clear row 1 by 0.005.
    const Scene scene = emittingFloorCube();
    HierarchicalOptions o = tight();
    o.epsilon = 2e-5;
    HierarchicalSolver solver(scene, o);
    solver.solve();
    const Mesh mesh = solver.leafMesh();
    const std::vector<Rgb> m = surfaceMeans(mesh, solver.leafRadiosity());
    std::printf("cube: %zu leaves %zu links floor %.4f ceiling %.4f walls %.4f %.4f %.4f %.4f\n",
                solver.stats().leaves, solver.stats().links, m[0].r, m[1].r, m[2].r, m[3].r, m[4].r,
                m[5].r);
    EXPECT_NEAR(m[0].r, 1.1044, 0.01 * 1.1044);
    EXPECT_GT(m[0].r, 1.0909 + 0.005);
    EXPECT_NEAR(m[1].r, 0.1708, 0.01 * 0.1708);
    for (int f = 2; f < 6; ++f) EXPECT_NEAR(m[size_t(f)].r, 0.1810, 0.01 * 0.1810) << f;
}

TEST(Hierarchical, CornellBoxMatchesThePathTracer) {
    // Each surface's area mean against the path tracer, which shares nothing with the solver but
    // the scene. Tolerance: 2 standard errors of the tracer plus 2.5%. Measured at the default
    // options: -2.7% (ceiling, red) to +0.9%; before the solver counted the open part of the
    // floor nodes under the blocks and kept links whose receiver crosses the source's plane,
    // -4.6% to +0.3%. The remaining deficit of the ceiling is not explained (it shrinks only
    // slowly with epsilon: -2.2% camera-seen at epsilon 1e-5).
    const Scene scene = cornellBox();
    HierarchicalSolver solver(scene, {});
    solver.solve();
    EXPECT_TRUE(solver.converged());
    // The tracer's area mean counts the floor under the blocks as black: each leaf's B stands for
    // its open part only (HierarchicalNode::exposed)
    const std::vector<int> leaves = solver.leafNodes();
    std::vector<Rgb> means(scene.surfaces.size(), Rgb(0.0));
    std::vector<double> areas(scene.surfaces.size(), 0.0);
    for (int i : leaves) {
        const HierarchicalNode& n = solver.nodes()[size_t(i)];
        means[size_t(n.surface)] += n.B * n.exposed * n.poly.area;
        areas[size_t(n.surface)] += n.poly.area;
    }
    for (size_t s = 0; s < means.size(); ++s) means[s] /= areas[s];
    const radtest::PathTracer tracer(scene);
    std::printf("cornell: %zu leaves, %zu links, %d sweeps, %.3f s links + %.3f s sweeps\n",
                solver.stats().leaves, solver.stats().links, solver.stats().iterations,
                solver.stats().refineSeconds, solver.stats().solveSeconds);
    for (size_t s = 0; s < scene.surfaces.size(); ++s) {
        Rgb mean, err;
        tracer.surfaceMean(int(s), 40000, 1234 + s, mean, err);
        for (int c = 0; c < 3; ++c) {
            if (mean[c] <= 0) continue;
            EXPECT_NEAR(means[s][c], mean[c], 2 * err[c] + 0.025 * mean[c])
                << scene.surfaces[s].name << " band " << c;
            std::printf("%-12s band %d: hierarchical %9.4f  path traced %9.4f +- %.4f (%+.2f%%)\n",
                        scene.surfaces[s].name.c_str(), c, means[s][c], mean[c], err[c],
                        100 * (means[s][c] - mean[c]) / mean[c]);
        }
    }
    // Links: far below the n² a full matrix of the leaves would need
    const double n = double(solver.stats().leaves);
    EXPECT_LT(double(solver.stats().links), 0.05 * n * n);
}

TEST(Hierarchical, LeafMeshHasNoCracksAtTVertices) {
    // Every vertex that lies inside another leaf's edge is listed as hanging, and its display
    // value is the interpolation along that edge: the two sides of the T meet.
    const Scene scene = cornellBox();
    HierarchicalSolver solver(scene, {});
    solver.solve();
    const Mesh mesh = solver.leafMesh();
    EXPECT_FALSE(mesh.hanging.empty());
    const std::vector<Radiosity> vb = vertexRadiosity(mesh, solver.leafRadiosity());
    for (const HangingVertex& h : mesh.hanging) {
        const point3 on =
            (1 - h.t) * mesh.vertices[size_t(h.from)] + h.t * mesh.vertices[size_t(h.to)];
        EXPECT_LT(glm::length(on - mesh.vertices[size_t(h.vertex)]), 1e-6);
        const Radiosity expect = (1 - h.t) * vb[size_t(h.from)] + h.t * vb[size_t(h.to)];
        EXPECT_LT(glm::length(vb[size_t(h.vertex)] - expect), 1e-9 * (1 + glm::length(expect)));
    }
}

TEST(Hierarchical, BadOptionsAreRefused) {
    const Scene scene = cornellBox();
    HierarchicalOptions o;
    o.epsilon = 0;
    EXPECT_THROW(HierarchicalSolver(scene, o), std::exception);
    o = {};
    o.minArea = -1;
    EXPECT_THROW(HierarchicalSolver(scene, o), std::exception);
}

TEST(Hierarchical, ClusteringStartsFromOneLinkAndKeepsFewer) {
    // The factory: hundreds of polygons. Without clusters the first candidates are every pair
    // of polygons (n²); with them, one link from the root cluster to itself, opened only where
    // the isotropic bound of its power exceeds epsilon. Cluster links replace whole blocks of
    // polygon pairs, so the final count is lower. The estimate from the clusters' centres and
    // projected areas is not exact: the surfaces' area means agree with the unclustered solve
    // within 5%, area-weighted (measured: 1.8%; 5% with isotropic clusters, whose cosine was
    // taken as 1/2, and before a cluster cut by a polygon's plane was opened).
    const Scene scene = loadSceneArgument("factory:1");
    HierarchicalOptions o;
    HierarchicalSolver flat(scene, o);
    flat.solve();
    o.clustering = true;
    HierarchicalSolver clustered(scene, o);
    clustered.solve();
    EXPECT_GT(clustered.stats().clusterLinks, 0u);
    EXPECT_LT(clustered.stats().links, flat.stats().links);
    const std::vector<Rgb> a = surfaceMeans(flat.leafMesh(), flat.leafRadiosity());
    const std::vector<Rgb> b = surfaceMeans(clustered.leafMesh(), clustered.leafRadiosity());
    double diff = 0, area = 0;
    const std::vector<double> areas = surfaceAreas(flat.leafMesh());
    for (size_t s = 0; s < a.size(); ++s)
        if (a[s].g > 0) diff += areas[s] * std::fabs(b[s].g - a[s].g) / a[s].g, area += areas[s];
    std::printf("factory:1: links %zu flat, %zu clustered (%zu cluster links); mean diff %.3f\n",
                flat.stats().links, clustered.stats().links, clustered.stats().clusterLinks,
                diff / area);
    EXPECT_LT(diff / area, 0.05);
}

namespace {
// The form factor from the whole of surface `from` to the whole of surface `to` that the links
// carry: the links partition the pairs of points (receiver, source) of the two trees, so the
// area-weighted sum of their factors over the receiver's area is the factor of the two roots.
double linkedFactor(const HierarchicalSolver& solver, int from, int to, bool withVisibility) {
    const auto& nodes = solver.nodes();
    double sum = 0, area = 0;
    for (const HierarchicalNode& n : nodes)
        if (n.surface == from && n.parent < 0) area += n.poly.area;
    for (const HierarchicalLink& l : solver.links()) {
        const HierarchicalNode& r = nodes[size_t(l.receiver)];
        const HierarchicalNode& s = nodes[size_t(l.source)];
        if (r.surface != from || s.surface != to) continue;
        sum += r.poly.area * double(l.F) * (withVisibility ? double(l.visibility) : 1.0);
    }
    return sum / area;
}
} // namespace

TEST(Hierarchical, TwoSquaresLinksCarryTheClosedForm) {
    // docs/ANALYTIC.md §1(c): parallel unit squares one apart, C11(1,1,1) = 0.1998248957, both
    // ways (equal areas). Nothing occludes, so every link's visibility is 1. Each link's factor
    // is Lambert's exact point value averaged at 4 points of its receiver (the midpoint rule of
    // a smooth integrand), and the solve refines where B x F is large: 0.5% is asserted once
    // solved (measured +0.06%).
    const Scene scene = twoSquares();
    HierarchicalOptions coarse;
    coarse.epsilon = 0.5; // nothing is refined: one link each way
    HierarchicalSolver one(scene, coarse);
    HierarchicalSolver refined(scene, {});
    refined.solve(); // refinement follows B: the emitter's links from the top wait for its light
    const double exact = 0.1998248957;
    const double f1 = linkedFactor(one, 1, 0, true), f2 = linkedFactor(refined, 1, 0, true);
    std::printf("two squares: one link %.6f, %zu links %.6f, exact %.6f\n", f1,
                refined.links().size(), f2, exact);
    EXPECT_EQ(one.links().size(), 2u);
    // 4 points over the whole square, where the point factor falls from 0.38 at the centre to
    // 0.14 at the corners: measured +4.0%, 5% allowed; the refined links must do 8 times better
    EXPECT_NEAR(f1, exact, 0.05 * exact);
    EXPECT_LT(std::fabs(f2 - exact), std::fabs(f1 - exact) / 8);
    EXPECT_NEAR(f2, exact, 0.005 * exact);
    EXPECT_NEAR(linkedFactor(refined, 0, 1, true), exact, 0.005 * exact);
    for (const HierarchicalLink& l : refined.links()) EXPECT_EQ(l.visibility, 1.0f);
}

TEST(Hierarchical, PerpendicularSquaresLinksCarryTheClosedForm) {
    // docs/ANALYTIC.md §1(c): unit squares at 90 degrees sharing an edge, C14(1,1,1) =
    // 0.2000437761. The point factor rises to 1/2 at the common edge (a kink the 4-point rule
    // misses), so the oracle's spread term refines the links there; what is left is bounded by
    // the smallest nodes along the edge: 1% asserted once solved at the default options
    // (measured +0.25% and +0.15%).
    const Scene scene = perpendicularSquares();
    HierarchicalSolver solver(scene, {});
    solver.solve();
    const double exact = 0.2000437761;
    const double f01 = linkedFactor(solver, 0, 1, true), f10 = linkedFactor(solver, 1, 0, true);
    std::printf(
        "perpendicular squares: %zu links, floor->wall %.6f, wall->floor %.6f, exact %.6f\n",
        solver.links().size(), f01, f10, exact);
    EXPECT_NEAR(f01, exact, 0.01 * exact);
    EXPECT_NEAR(f10, exact, 0.01 * exact);
}

TEST(Hierarchical, LinksGrowFarSlowerThanTheSquareOfTheLeaves) {
    // A full matrix of n leaves needs n² factors; the hierarchy's links grow as a power of the
    // leaves well below 2 (Hanrahan et al. argue O(n) for a fixed scene as epsilon falls; near
    // edges, where every level is refined, more). The closed cube at three epsilons, each 4
    // times finer (the smallest area with it): measured 840 -> 4 788 leaves and 7.9 -> 17.5 links
    // a leaf, links ~ leaves^1.46. Asserted: an exponent below 1.6 (2 would be the matrix).
    const Scene scene = emittingFloorCube();
    std::vector<double> leaves, links;
    for (double eps : {8e-4, 2e-4, 5e-5}) {
        HierarchicalOptions o;
        o.epsilon = eps;
        o.minArea = eps / 10;
        o.tolerance = 1e-4;
        HierarchicalSolver solver(scene, o);
        solver.solve();
        leaves.push_back(double(solver.stats().leaves));
        links.push_back(double(solver.stats().links));
        std::printf("cube, epsilon %.0e: %zu leaves, %zu links, %.1f links a leaf\n", eps,
                    solver.stats().leaves, solver.stats().links, links.back() / leaves.back());
    }
    EXPECT_GT(leaves[2], 4 * leaves[0]); // the leaves did grow
    const double exponent = std::log(links[2] / links[0]) / std::log(leaves[2] / leaves[0]);
    std::printf("links ~ leaves^%.2f\n", exponent);
    EXPECT_LT(exponent, 1.6);
    EXPECT_LT(links[2], 0.01 * leaves[2] * leaves[2]); // against the matrix's n²
}

TEST(Hierarchical, VisibilityMatchesTheExactShadowOfAnOccluder) {
    // A unit emitter at z = 1 facing down, the unit floor at z = 0, and a black square
    // [0.35, 0.65]² at z = 0.5 between them. From a floor point p the occluder hides exactly its
    // projection from p onto the emitter's plane, the square [2a - p, 2b - p]² (clipped to the
    // emitter), so the occluded point factor is Lambert's value for the emitter less Lambert's
    // for that square: integrated over the floor (200 x 200 midpoints, whose error is far below
    // the rays') it is the floor's exact factor to the emitter through the occluder. The links
    // carry F x their visibility fraction (4 rays each): measured -0.47%, 1.5% is allowed (the
    // rays are few per link but many links share the penumbra); without the occluder
    // the factor would be C11(1,1,1) = 0.1998, the shadow takes about a fifth of it.
    Scene scene;
    const int white = scene.addMaterial({"white", {0.5, 0.5, 0.5}, {0, 0, 0}});
    const int lit = scene.addMaterial({"lit", {0, 0, 0}, {1, 1, 1}});
    const int black = scene.addMaterial({"black", {0, 0, 0}, {0, 0, 0}});
    scene.addSurface("floor", white, {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}});
    scene.addSurface("emitter", lit, {{{0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1}}});
    const double a = 0.35, b = 0.65;
    scene.addSurface("occluder", black, {{{a, a, 0.5}, {b, a, 0.5}, {b, b, 0.5}, {a, b, 0.5}}});

    const int n = 200;
    double exact = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const point3 p((i + 0.5) / n, (j + 0.5) / n, 0);
            const vec3 up(0, 0, 1);
            double f = pointToPolygon(p, up, {{0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1}});
            const double x0 = std::max(0.0, 2 * a - p.x), x1 = std::min(1.0, 2 * b - p.x);
            const double y0 = std::max(0.0, 2 * a - p.y), y1 = std::min(1.0, 2 * b - p.y);
            if (x0 < x1 && y0 < y1)
                f -= pointToPolygon(p, up, {{x0, y0, 1}, {x0, y1, 1}, {x1, y1, 1}, {x1, y0, 1}});
            exact += f / (n * n);
        }
    HierarchicalSolver solver(scene, {});
    solver.solve();
    const double linked = linkedFactor(solver, 0, 1, true);
    std::printf("shadow: exact %.5f, links %.5f (%+.2f%%), unoccluded %.5f, %zu links\n", exact,
                linked, 100 * (linked - exact) / exact, linkedFactor(solver, 0, 1, false),
                solver.links().size());
    EXPECT_NEAR(linked, exact, 0.015 * exact);
    EXPECT_NEAR(linkedFactor(solver, 0, 1, false), 0.1998248957, 0.005 * 0.1998248957);
}

TEST(Hierarchical, ContactCutsLeaveNoLeafUnderTheBlocks) {
    // With contact cuts the floor's trees start from its cells cut along the blocks' outlines,
    // the buried pieces dropped: the floor's leaves cover the floor less the two footprints
    // exactly (each block is a vertical prism, so its footprint has the area of its top), and
    // none of them is partly hidden. Without cuts the leaves cover the whole floor and some
    // straddle the outlines. The display mesh keeps no crack at the T-vertices the cuts make.
    const Scene scene = cornellBox();
    const vec3 up{0, 1, 0};
    double floor = 0, footprints = 0;
    for (const Surface& s : scene.surfaces)
        for (const Polygon& p : s.polygons) {
            if (s.name == "floor") floor += p.area;
            if (s.name.find("block") != std::string::npos && glm::dot(p.normal, up) > 0.999)
                footprints += p.area;
        }
    ASSERT_GT(footprints, 0.0);
    for (bool cuts : {false, true}) {
        HierarchicalOptions o;
        o.contactCuts = cuts;
        HierarchicalSolver solver(scene, o);
        double area = 0;
        int straddling = 0;
        for (int i : solver.leafNodes()) {
            const HierarchicalNode& n = solver.nodes()[size_t(i)];
            if (scene.surfaces[size_t(n.surface)].name != "floor") continue;
            area += n.poly.area;
            straddling += n.exposed > 0 && n.exposed < 1;
        }
        std::printf("contact cuts %s: floor leaves %.6g of %.6g (footprints %.6g), %d straddling\n",
                    cuts ? "on" : "off", area, floor, footprints, straddling);
        if (cuts) {
            EXPECT_NEAR(area, floor - footprints, 1e-9 * floor);
            EXPECT_EQ(straddling, 0);
        } else {
            EXPECT_NEAR(area, floor, 1e-9 * floor);
            EXPECT_GT(straddling, 0);
        }
    }
    HierarchicalOptions o;
    o.contactCuts = true;
    HierarchicalSolver solver(scene, o);
    solver.solve();
    const Mesh mesh = solver.leafMesh();
    EXPECT_FALSE(mesh.hanging.empty());
    for (const HangingVertex& h : mesh.hanging) {
        const point3 on =
            (1 - h.t) * mesh.vertices[size_t(h.from)] + h.t * mesh.vertices[size_t(h.to)];
        EXPECT_LT(glm::length(on - mesh.vertices[size_t(h.vertex)]), 1e-6);
    }
}

TEST(Hierarchical, FormFactorOracleLinksGrowLinearlyWithTheLeaves) {
    // Hanrahan et al.'s claim, in the regime where they made it: the form-factor oracle at a
    // fixed epsilon, the smallest area falling 4 times a step. Pairs of nodes that touch (the
    // cube's edges) are split down to the smallest area, far pairs stay coarse, and each new
    // leaf adds a bounded number of links: links ~ leaves^p with p about 1. Measured on the
    // closed cube at epsilon 0.05: 1 248 -> 7 584 leaves, 15.4 -> 11.0 links a leaf, p = 0.81.
    // Asserted: p within [0.7, 1.1], where the power oracle's p is 1.46 (the test above).
    const Scene scene = emittingFloorCube();
    std::vector<double> leaves, links;
    for (double minArea : {1.6e-3, 4e-4, 1e-4}) {
        HierarchicalOptions o;
        o.oracle = HierarchicalOracle::formFactor;
        o.epsilon = 0.05;
        o.minArea = minArea;
        o.tolerance = 1e-4;
        HierarchicalSolver solver(scene, o);
        solver.solve();
        EXPECT_TRUE(solver.converged());
        leaves.push_back(double(solver.stats().leaves));
        links.push_back(double(solver.stats().links));
        std::printf("cube, form factor 0.05, min area %.1e: %zu leaves, %zu links (%.1f a leaf)\n",
                    minArea, solver.stats().leaves, solver.stats().links,
                    links.back() / leaves.back());
    }
    EXPECT_GT(leaves[2], 4 * leaves[0]);
    const double p = std::log(links[2] / links[0]) / std::log(leaves[2] / leaves[0]);
    std::printf("links ~ leaves^%.2f\n", p);
    EXPECT_GT(p, 0.7);
    EXPECT_LT(p, 1.1);
}

TEST(Hierarchical, ClusteredCornellBoxKeepsTheFaceThatLooksAway) {
    // With clusters, the short block's front face (it looks out of the open box) gathers from
    // the floor in front of it. A cluster of floor pieces whose centre lies behind that face's
    // plane gave a zero factor from the centres, and the link was dropped: the face lost two
    // thirds of its light (B 0.0067 against 0.0204 unclustered, green band). A cluster whose
    // sphere a polygon's plane crosses is now opened. Asserted: every face of the blocks within
    // 5% of the unclustered solve (measured: 1.5% at most).
    const Scene scene = cornellBox();
    std::vector<std::map<int, double>> means(2);
    for (int clustered : {0, 1}) {
        HierarchicalOptions o;
        o.epsilon = 1e-4;
        o.contactCuts = true;
        o.clustering = clustered == 1;
        HierarchicalSolver solver(scene, o);
        solver.solve();
        std::map<int, double> area;
        for (int i : solver.leafNodes()) {
            const HierarchicalNode& n = solver.nodes()[size_t(i)];
            if (scene.surfaces[size_t(n.surface)].name.find("block") == std::string::npos) continue;
            means[size_t(clustered)][n.polygon] += n.poly.area * n.B.g;
            area[n.polygon] += n.poly.area;
        }
        for (auto& [p, m] : means[size_t(clustered)]) m /= area[p];
    }
    ASSERT_EQ(means[0].size(), 10u); // the five faces of each block
    for (auto& [p, flat] : means[0]) {
        std::printf("block face %d: %.4f unclustered, %.4f clustered\n", p, flat, means[1][p]);
        EXPECT_NEAR(means[1][p], flat, 0.05 * flat) << "polygon " << p;
    }
}
