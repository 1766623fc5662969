// What every solver of the course offers the solve pipeline (core/solvers/pipeline.h): progressive
// refinement (core/solvers/progressive.h) shoots one patch per step, the full-matrix solvers
// (core/solvers/matrix_solver.h: Gauss-Seidel, Jacobi) sweep the whole system per step. Both stop
// on a measure (the unshot fraction, the relative residual), keep a history, balance the energy,
// and continue their solution on a mesh refined by adaptive subdivision.
#pragma once

#include "core/formfactors/formfactor_row.h"
#include "core/mesh/adaptive.h"
#include "core/mesh/mesh.h"
#include "core/solvers/energy_balance.h"
#include "core/solvers/solver_progress.h"

#include <vector>

namespace rad {

// One line of a solver's history: after step `step` (a shot or a sweep, counted over every pass
// of subdivision), the measure it stops on; the patch that shot, -1 for a sweep.
struct StepRecord {
    int step = 0;
    int patch = -1;
    double measure = 0;
};

class Solver {
  public:
    virtual ~Solver() = default;

    virtual const char* method() const = 0; // "progressive", "gauss-seidel", "jacobi"
    // One step (a shot, a sweep); false when there was nothing left to do.
    virtual bool step() = 0;
    // Steps until converged or at the step limit; returns the number of steps done by this call.
    virtual int solve(const ProgressCallback& progress = {}) = 0;
    virtual bool converged() const = 0;
    virtual int iterations() const = 0; // steps so far, over every pass
    virtual double measure() const = 0; // unshot fraction (progressive) or relative residual
    virtual std::vector<StepRecord> stepHistory() const = 0;

    virtual const std::vector<Radiosity>& radiosity() const = 0; // per element, W/m²
    // What to display while converging (progressive adds its ambient term); the solution itself
    // by default.
    virtual std::vector<Radiosity> displayRadiosity() const { return radiosity(); }
    virtual EnergyBalance energy() const = 0; // watts per band

    // Adaptive subdivision: after subdivide() split elements of the solver's mesh, continue the
    // solution on the refined mesh; `rows` has one receiver per element of it.
    virtual void refine(const Refinement& refinement, FormFactorRow& rows,
                        const ProgressCallback& progress = {}) = 0;
    // refine() a piece at a time, for a window that keeps drawing (SolvePipeline's
    // beginAdaptivePass): beginRefine does everything but the rows still to compute,
    // refineStep(count) computes up to `count` of them and returns how many remain, stopRefine
    // gives up the rest (their elements keep the radiosity inherited from their parent). By
    // default beginRefine is the whole refine() and nothing remains.
    virtual void beginRefine(const Refinement& refinement, FormFactorRow& rows) {
        refine(refinement, rows);
    }
    virtual size_t refineStep(size_t /*count*/) { return 0; }
    virtual size_t refineRowsLeft() const { return 0; }
    virtual void stopRefine() {}
};

} // namespace rad
