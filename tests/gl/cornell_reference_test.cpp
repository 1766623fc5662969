// The Cornell box solved by progressive refinement with hemicubes, against an independent Monte
// Carlo path tracer (tests/support/path_tracer.h) that uses no mesh, no form factor and no GL:
// the area-mean radiosity of every named surface must agree.
#include "core/mesh/mesh.h"
#include "core/mesh/surface_means.h"
#include "core/scene/builtin_scenes.h"
#include "core/solvers/progressive.h"
#include "gl/hemicube_renderer.h"
#include "shell/common/headless.h"
#include "support/path_tracer.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace rad;

TEST(CornellReference, ProgressiveHemicubeSolveMatchesPathTracedSurfaceMeans) {
    const auto ctx = makeHeadlessContext(16, 16);
    Scene scene = cornellBox();
    ProgressiveOptions po;
    Mesh mesh = meshScene(scene, {100, 25}); // 100 mm patches shoot, 25 mm elements receive
    HemicubeSettings hs;
    hs.resolution = 128;
    HemicubeRow rows(mesh, hs);
    po.stopFraction = 1e-3; // 0.1% of the emitted power left unshot: far below the tolerance
    ProgressiveSolver solver(mesh, rows, po);
    solver.solve();

    const std::vector<Rgb> means = surfaceMeans(mesh, solver.radiosity());
    radtest::PathTracer tracer(scene);
    for (size_t s = 0; s < scene.surfaces.size(); ++s) {
        Rgb mean, err;
        tracer.surfaceMean(int(s), 40000, 1234 + s, mean, err);
        const Rgb& solved = means[s];
        for (int c = 0; c < 3; ++c) {
            // Tolerance: 4 standard errors of the path tracer, plus 3% for the discretisation.
            // Measured here: within 0.8% on every surface but the tall block (+2.6%, about
            // 3 standard errors of the tracer). Shooting from the plain patch centres instead of
            // where the unshot energy is made the solve 1-3% low: a floor patch half under a
            // block shot its lit half's energy from inside the block.
            double tol = 4 * err[c] + 0.03 * mean[c];
            EXPECT_NEAR(solved[c], mean[c], tol) << scene.surfaces[s].name << " band " << c;
            std::printf("%-12s band %d: radiosity %9.4f  path traced %9.4f +- %.4f  (%+.2f%%)\n",
                        scene.surfaces[s].name.c_str(), c, solved[c], mean[c], err[c],
                        100 * (solved[c] - mean[c]) / mean[c]);
        }
    }
}

// docs/ANALYTIC.md §5's closed cube with an emitting floor: a fine mesh converges to the true
// per-face means (the table's row 3, which the path tracer measures), not to the
// one-element-per-face values of its row 1 (1.0909 / 0.1817 / 0.1818), because radiosity varies
// across each face.
TEST(CubeReference, FineMeshMatchesPathTracedFaceMeans) {
    const auto ctx = makeHeadlessContext(16, 16);
    Scene scene = emittingFloorCube();
    Mesh mesh = meshScene(scene, {0.25, 0.0625});
    HemicubeRow rows(mesh, {});
    ProgressiveOptions po;
    po.stopFraction = 1e-4;
    ProgressiveSolver solver(mesh, rows, po);
    solver.solve();
    const std::vector<Rgb> means = surfaceMeans(mesh, solver.radiosity());
    radtest::PathTracer tracer(scene);
    for (size_t s = 0; s < 6; ++s) {
        Rgb mean, err;
        tracer.surfaceMean(int(s), 100000, 99 + s, mean, err);
        // 4 standard errors of the tracer plus 1% for the mesh (1/16 of a face per element).
        EXPECT_NEAR(means[s].r, mean.r, 4 * err.r + 0.01 * mean.r) << scene.surfaces[s].name;
    }
    // And the floor is clearly above the table's constant-per-face 1.0909.
    EXPECT_GT(means[0].r, 1.0909 + 0.005);
}
