// The full-matrix iterative solvers of course step 7 share everything but the sweep itself:
// they start from B = E, take the relative residual after each sweep, keep the history, and stop
// below the tolerance or at the sweep limit. A solver derived from this says only how one sweep
// updates B (core/solvers/gauss_seidel.h, core/solvers/jacobi.h): read those two side by side, they
// differ by whether an element sees the values updated earlier in the same sweep.
#pragma once

#include "core/solvers/bounded_history.h"
#include "core/solvers/radiosity_system.h"

#include <string>

namespace rad {

class IterativeSolver {
  public:
    virtual ~IterativeSolver() = default;
    IterativeSolver(const IterativeSolver&) = delete;
    IterativeSolver& operator=(const IterativeSolver&) = delete;

    void restart(std::vector<Radiosity> start); // a new starting B (e.g. after refinement)
    double sweep();                             // one sweep; returns the residual after it
    bool converged() const { return residual_ < options_.tolerance; }
    // Sweeps until converged or maxIterations; returns the number of sweeps done by this call.
    int solve(const ProgressCallback& progress = {});

    const std::vector<Radiosity>& radiosity() const { return B_; }
    double residual() const { return residual_; }
    int iterations() const { return int(history_.steps()); }
    const std::vector<IterationRecord>& history() const { return history_.records(); }
    const IterativeOptions& options() const { return options_; }

  protected:
    // Starts from B = E. `name` is what progress reports call the method.
    IterativeSolver(const RadiositySystem& system, IterativeOptions options, std::string name);
    // One sweep: replaces B by its next iterate.
    virtual void update(std::vector<Radiosity>& B) const = 0;

    const RadiositySystem& system_;

  private:
    IterativeOptions options_;
    std::string name_;
    std::vector<Radiosity> B_;
    double residual_ = 0;
    BoundedHistory<IterationRecord> history_; // at most BoundedHistory::maxRecords lines
};

// A solver's residual against its sweeps, for a plot: (0, `start`), the residual of B = E, then
// (sweep, residual) for each recorded sweep. None (an empty curve) for a null solver.
std::vector<vec2> residualCurve(const IterativeSolver* solver, double start);

} // namespace rad
