// The three solvers on one mesh: Gauss-Seidel, Jacobi and progressive refinement agree, Gauss-
// Seidel needs fewer sweeps than Jacobi, and at convergence the absorbed power equals the
// emitted power in a closed scene (docs/ANALYTIC.md §3.1).
#include "test_rows.h"

#include "core/base/error.h"
#include "core/scene/builtin_scenes.h"
#include "core/solvers/gauss_seidel.h"
#include "core/solvers/jacobi.h"
#include "core/solvers/progressive.h"
#include "core/solvers/radiosity_system.h"

#include <gtest/gtest.h>

using namespace rad;
using namespace radtest;

namespace {

// The emitting-floor cube with a coloured, non-uniform reflectance per face, so the bands and
// faces differ; patches = elements of 0.25 (96).
Scene colouredCube() {
    Scene s = emittingFloorCube();
    const Rgb rhos[6] = {{0.5, 0.5, 0.5}, {0.8, 0.7, 0.6}, {0.7, 0.1, 0.1},
                         {0.1, 0.6, 0.1}, {0.3, 0.3, 0.9}, {0.9, 0.9, 0.9}};
    for (size_t f = 0; f < 6; ++f) {
        Material m = s.materialOf(s.surfaces[f]);
        m.rho = rhos[f];
        s.surfaces[f].material = s.addMaterial(m);
    }
    return s;
}

// Rows averaged over 8 x 8 points of the shooter: close to the area-averaged, reciprocal factors,
// so a gathering solver (row of the receiver) and a shooting one (row of the shooter, used through
// reciprocity) see the same system to well under 0.1%.
constexpr int samples = 8;

} // namespace

TEST(SolverAgreement, GaussSeidelJacobiAndProgressiveAgree) {
    Mesh mesh = meshScene(colouredCube(), {0.25, 0.25});
    ExactRow rows(mesh);
    SystemOptions so;
    so.samples = samples;
    RadiositySystem system(mesh, rows, so);
    const IterativeOptions io{1e-8, 1000};
    GaussSeidel gs(system, io);
    gs.solve();
    Jacobi jacobi(system, io);
    jacobi.solve();
    ASSERT_TRUE(gs.converged());
    ASSERT_TRUE(jacobi.converged());
    ProgressiveOptions po;
    po.stopFraction = 1e-6; // leaves at most rho_max x 1e-6 of the light unshot
    po.samples = samples;
    ProgressiveSolver prog(mesh, rows, po);
    prog.solve();
    ASSERT_TRUE(prog.converged());

    for (size_t i = 0; i < mesh.elements.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            const double ref = gs.radiosity()[i][c];
            EXPECT_NEAR(jacobi.radiosity()[i][c], ref, 0.005 * ref)
                << "element " << i << " band " << c;
            EXPECT_NEAR(prog.radiosity()[i][c], ref, 0.005 * ref)
                << "element " << i << " band " << c;
        }
}

TEST(SolverAgreement, GaussSeidelNeedsFewerSweepsThanJacobi) {
    Mesh mesh = meshScene(colouredCube(), {0.25, 0.25});
    ExactRow rows(mesh);
    RadiositySystem system(mesh, rows);
    const IterativeOptions io{1e-6, 1000};
    GaussSeidel gs(system, io);
    gs.solve();
    Jacobi jacobi(system, io);
    jacobi.solve();
    ASSERT_TRUE(gs.converged());
    ASSERT_TRUE(jacobi.converged());
    EXPECT_LT(gs.iterations(), jacobi.iterations());
    // The history shows it sweep by sweep: after the same number of sweeps, GS is further down.
    ASSERT_GE(jacobi.history().size(), gs.history().size());
    for (size_t k = 1; k < gs.history().size(); ++k)
        EXPECT_LT(gs.history()[k].residual, jacobi.history()[k].residual) << "sweep " << k + 1;
    // Both histories fall (a contraction: the spectral radius is at most max rho < 1).
    for (size_t k = 1; k < jacobi.history().size(); ++k)
        EXPECT_LT(jacobi.history()[k].residual, jacobi.history()[k - 1].residual);
}

TEST(SolverAgreement, AbsorbedEqualsEmittedAtConvergence) {
    Mesh mesh = meshScene(colouredCube(), {0.25, 0.25});
    ExactRow rows(mesh);
    // Progressive: bookkeeping after every shot (emitted = absorbed + unshot + escaped, the
    // escaped part is the row-sum error, nil in a closed box with exact factors).
    ProgressiveOptions po;
    po.stopFraction = 1e-4;
    ProgressiveSolver prog(mesh, rows, po);
    double lastUnshot = 1e300;
    while (!prog.converged()) {
        ASSERT_GE(prog.shoot(), 0);
        EnergyBalance e = prog.energy();
        EXPECT_NEAR(e.escaped().r, 0, 1e-9 * e.emitted.r);
        EXPECT_LE(e.unshot.r + e.unshot.g + e.unshot.b, lastUnshot * (1 + 1e-12));
        lastUnshot = e.unshot.r + e.unshot.g + e.unshot.b;
    }
    EnergyBalance e = prog.energy();
    // Unshot below 1e-4 of the emitted: absorbed = emitted within 1% in every band.
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(e.absorbed[c], e.emitted[c], 0.01 * e.emitted[c]);

    // Gauss-Seidel: absorbed sum A (1 - rho) H against emitted.
    RadiositySystem system(mesh, rows);
    GaussSeidel gs(system, {1e-8, 1000});
    gs.solve();
    EnergyBalance g = system.energy(gs.radiosity());
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(g.absorbed[c], g.emitted[c], 0.01 * g.emitted[c]);
    // The unit cube emits 1 W/m² x 1 m² (metresPerUnit 1) in each band.
    EXPECT_NEAR(g.emitted.r, 1.0, 1e-12);
}

TEST(SolverSystem, RefusesAMatrixAboveTheMemoryLimit) {
    Mesh mesh = meshScene(emittingFloorCube(), {0, 0.125}); // 384 elements: 589 824 bytes
    ExactRow rows(mesh);
    SystemOptions so;
    so.memoryLimit = 100000;
    so.raiseHint = "raise it with --matrix-memory";
    try {
        RadiositySystem system(mesh, rows, so);
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("589824 bytes"), std::string::npos) << what;
        EXPECT_NE(what.find("--matrix-memory"), std::string::npos) << what;
        EXPECT_NE(what.find("progressive"), std::string::npos) << what;
    }
    EXPECT_EQ(matrixBytes(384), 384u * 384u * 4u);
}
