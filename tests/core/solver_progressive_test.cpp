// Progressive refinement's own claims: shooting the largest unshot power first converges in
// fewer shots than shooting in turn, both to the same solution; and the ambient term (Cohen et
// al. 1988) brings the early display closer to the converged radiosity without changing it.
#include "test_rows.h"

#include "core/scene/builtin_scenes.h"
#include "core/solvers/progressive.h"

#include <gtest/gtest.h>

using namespace rad;
using namespace radtest;

TEST(SolverProgressive, LargestUnshotFirstNeedsFewerShotsThanSequential) {
    // The Cornell box (one small light): sequential order spends shots on patches that hold
    // little. Rows with occlusion (each receiver's centre tested by a ray).
    Scene scene = cornellBox();
    Mesh mesh = meshScene(scene, {140, 140});
    ExactRow rows(mesh, allPolygons(scene));
    ProgressiveOptions largest, sequential;
    largest.stopFraction = sequential.stopFraction = 1e-3;
    sequential.order = ShootingOrder::Sequential;
    ProgressiveSolver a(mesh, rows, largest), b(mesh, rows, sequential);
    a.solve();
    b.solve();
    ASSERT_TRUE(a.converged());
    ASSERT_TRUE(b.converged());
    EXPECT_LT(a.shots(), b.shots());
    // The same solution: each stops with under 1e-3 of the emitted power unshot, which leaves
    // the radiosities a few tenths of a percent short at most; 2% still tells a missing bounce
    // (rho ~ 0.7: tens of percent).
    for (size_t i = 0; i < mesh.elements.size(); ++i)
        EXPECT_NEAR(a.radiosity()[i].r, b.radiosity()[i].r, 0.02 * a.radiosity()[i].r)
            << "element " << i;
    // The history records every shot, its patch and a falling unshot fraction (largest first).
    ASSERT_EQ(a.history().size(), size_t(a.shots()));
    for (size_t k = 1; k < a.history().size(); ++k)
        EXPECT_LE(a.history()[k].unshotFraction, a.history()[k - 1].unshotFraction + 1e-15);
}

TEST(SolverProgressive, AmbientTermImprovesTheEarlyDisplayOnly) {
    // White furnace (B = 2 everywhere at convergence). After a few shots most light is still
    // unshot: B alone is far below 2, B + rho x ambient much nearer.
    Mesh mesh = meshScene(furnaceCube(), {0.5, 0.25});
    ExactRow rows(mesh);
    ProgressiveSolver solver(mesh, rows);
    for (int k = 0; k < 5; ++k) solver.shoot();
    const auto& B = solver.radiosity();
    const auto display = solver.displayRadiosity();
    double errB = 0, errDisplay = 0;
    for (size_t i = 0; i < B.size(); ++i)
        errB += std::abs(B[i].r - 2), errDisplay += std::abs(display[i].r - 2);
    EXPECT_LT(errDisplay, 0.5 * errB);
    EXPECT_GT(solver.ambient().r, 0);
    // Not added to the solution: at convergence the ambient term vanishes with the unshot power.
    ProgressiveOptions o;
    o.stopFraction = 1e-6;
    ProgressiveSolver converged(mesh, rows, o);
    converged.solve();
    EXPECT_LT(converged.ambient().r, 1e-5);
}
