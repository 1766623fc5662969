// The numbers at their limits, in the library: mesh sizes counted in double and refused above
// the element limit before anything is allocated, a solver history that stays bounded however
// long the run, emission bounded so every derived quantity is finite, option numbers that
// underflow, the adaptive cap that keeps every pass's matrix within its limit, and the shots
// progressive refinement needs, estimated from rho.
#include "test_rows.h"

#include "core/base/error.h"
#include "core/io/text_parse.h"
#include "core/mesh/mesh.h"
#include "core/scene/builtin_scenes.h"
#include "core/solvers/bounded_history.h"
#include "core/solvers/pipeline.h"
#include "core/solvers/progressive.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rad;
using namespace radtest;

TEST(MeshLimits, TinyElementSizesAreCountedAndRefusedBeforeMeshing) {
    const Scene s = cornellBox();
    // 1e-9 once overflowed the cut count to one element per polygon; 3e-7 asked for 1e19
    for (double size : {3e-7, 1e-9, 1e-320}) {
        MeshOptions o;
        o.elementSize = size;
        EXPECT_GT(estimateElements(s, o), o.maxElements) << size;
        try {
            meshScene(s, o);
            ADD_FAILURE() << size << " was meshed";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("above the limit"), std::string::npos) << e.what();
        }
    }
    // The estimate is the uniform mesh's count where no cut is tied to a neighbour's: the unit
    // cube in 0.25 faces has 6 x 16 elements
    MeshOptions cube;
    cube.elementSize = 0.25;
    EXPECT_EQ(estimateElements(emittingFloorCube(), cube), 96.0);
    EXPECT_EQ(meshScene(emittingFloorCube(), cube).elements.size(), 96u);
    // A limit below the count refuses it
    cube.maxElements = 95;
    EXPECT_THROW(meshScene(emittingFloorCube(), cube), InputError);
}

TEST(SolverHistory, StaysBoundedAndEvenlySpacedOverAnyRun) {
    BoundedHistory<int> h;
    const long steps = 1000000;
    for (long k = 1; k <= steps; ++k) h.add(int(k));
    EXPECT_EQ(h.steps(), steps);
    EXPECT_LT(h.records().size(), BoundedHistory<int>::maxRecords);
    EXPECT_GT(h.records().size(), BoundedHistory<int>::maxRecords / 4);
    // Every record kept is a step that is a multiple of the stride, in order, none missing
    for (size_t i = 0; i < h.records().size(); ++i)
        EXPECT_EQ(h.records()[i], long(i + 1) * h.stride()) << i;
    // A run below the bound keeps every step
    BoundedHistory<int> short_;
    for (int k = 1; k <= 1000; ++k) short_.add(k);
    EXPECT_EQ(short_.records().size(), 1000u);
}

TEST(EmissionLimits, KeBeyondTheBoundIsRefusedSoPowerStaysFinite) {
    Scene s = emittingFloorCube();
    for (Material& m : s.materials)
        if (m.emission.r > 0) m.emission = Rgb(1e308);
    EXPECT_THROW(s.validate(), InputError);
    for (Material& m : s.materials)
        if (m.emission.r > 0) m.emission = Rgb(maxEmission);
    s.validate();
    // At the bound, with coordinates below 1e9 units, the power and B/(1 - rho) are finite in
    // single precision (PLY, PFM, GL)
    const double power = maxEmission * 1e18 * 1e6; // E x (1e9)² x a million polygons
    EXPECT_TRUE(std::isfinite(float(power / 1e30)));
    EXPECT_TRUE(std::isfinite(float(maxEmission / (1 - 0.999999))));
}

TEST(OptionNumbers, AnUnderflowIsANumberAnOverflowIsNot) {
    EXPECT_GT(parseNumber("1e-320", "--element-size"), 0.0); // subnormal, not zero
    EXPECT_EQ(parseNumber("1e-400", "--element-size"), 0.0);
    EXPECT_THROW(parseNumber("1e400", "--element-size"), InputError);
    EXPECT_THROW(parseNumber("nan", "--element-size"), InputError);
    EXPECT_THROW(parseNumber("inf", "--element-size"), InputError);
}

TEST(AdaptiveLimits, EveryPassFitsTheMatrixLimitSetBeforeTheFirstSolve) {
    PipelineOptions o;
    o.mesh = {0.5, 0.5}; // 24 elements
    o.method = SolveMethod::jacobi;
    o.iterative.tolerance = 1e-6;
    AdaptiveOptions a;
    a.threshold = 1e-9; // split everything that differs at all
    a.minSize = 1e-6;
    o.adaptive = a;
    o.adaptivePasses = 20;                            // 24 x 4^20 elements if nothing stopped it
    o.system.memoryLimit = 200 * 200 * sizeof(float); // a matrix of 200 elements at most
    SolvePipeline p(emittingFloorCube(), o,
                    [](const Mesh& m) { return std::make_unique<ExactRow>(m); });
    EXPECT_DOUBLE_EQ(p.stats().adaptiveWorstCase, 24 * std::pow(4.0, 20));
    EXPECT_EQ(p.stats().adaptiveCap, 200u);
    EXPECT_NO_THROW(p.run()); // once refused after a solve, at the pass that outgrew the limit
    EXPECT_LE(p.mesh().elements.size(), 200u);
    EXPECT_GT(p.mesh().elements.size(), 24u);
}

TEST(ProgressiveShots, EstimatedFromRhoForAClosedRoom) {
    const Scene cube = emittingFloorCube(); // rho = 0.5 everywhere
    MeshOptions o{0.5, 0.5};
    const Mesh m = meshScene(cube, o);
    // The unshot fraction falls as 0.5^k: 0.01 after ln 0.01 / ln 0.5 = 6.64 bounces
    EXPECT_NEAR(estimatedShots(m, 0.01), std::log(0.01) / std::log(0.5) * m.patches.size(), 1e-9);
    // The closed cube really needs a number of shots of that order (between a third and three
    // times the estimate), not orders of magnitude more or less
    ExactRow rows(m);
    ProgressiveOptions po;
    po.stopFraction = 0.01;
    ProgressiveSolver solver(m, rows, po);
    solver.solve();
    ASSERT_TRUE(solver.converged());
    EXPECT_GT(solver.shots(), estimatedShots(m, 0.01) / 3);
    EXPECT_LT(solver.shots(), estimatedShots(m, 0.01) * 3);
    // rho = 0.999999 needs millions of bounces per patch
    Scene bright = cube;
    for (Material& mat : bright.materials) mat.rho = Rgb(0.999999);
    const Mesh mb = meshScene(bright, o);
    EXPECT_GT(estimatedShots(mb, 0.01), 4e6 * mb.patches.size());
}
