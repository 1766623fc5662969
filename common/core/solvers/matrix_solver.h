// The full-matrix solvers of course step 7 behind the solver interface (core/solvers/solver.h):
// the system of core/solvers/radiosity_system.h assembled once per mesh, swept by Gauss-Seidel
// or Jacobi. After adaptive subdivision the refined mesh gets a new system, and the sweeps start
// again from the solution so far, each new element taking its parent's radiosity
// (inheritRadiosity), so far fewer sweeps are needed than from B = E.
#pragma once

#include "core/solvers/iterative_solver.h"
#include "core/solvers/radiosity_system.h"
#include "core/solvers/solver.h"

#include <memory>

namespace rad {

enum class Sweep {
    gaussSeidel, // each element sees the values updated earlier in the same sweep
    jacobi,      // each element sees the previous sweep's values only
};

class MatrixSolver : public Solver {
  public:
    // Assembles the system of `mesh` from `rows` (reporting each row to `progress`) and starts
    // from B = E. Throws InputError when the matrix would exceed system.memoryLimit. The mesh
    // must outlive the solver; `rows` is only used here and in refine().
    MatrixSolver(const Mesh& mesh, FormFactorRow& rows, Sweep sweep,
                 const SystemOptions& system = {}, const IterativeOptions& iterative = {},
                 const ProgressCallback& progress = {});

    const char* method() const override;
    bool step() override; // one sweep
    int solve(const ProgressCallback& progress = {}) override;
    bool converged() const override { return sweeps_->converged(); }
    int iterations() const override { return earlier_ + sweeps_->iterations(); }
    double measure() const override { return sweeps_->residual(); }
    std::vector<StepRecord> stepHistory() const override;
    const std::vector<Radiosity>& radiosity() const override { return sweeps_->radiosity(); }
    EnergyBalance energy() const override { return system_->energy(radiosity()); }
    // A new system for the refined mesh, started from the inherited solution.
    void refine(const Refinement& refinement, FormFactorRow& rows,
                const ProgressCallback& progress = {}) override;

    const RadiositySystem& system() const { return *system_; }

  private:
    void assemble(FormFactorRow& rows, const ProgressCallback& progress);

    const Mesh& mesh_;
    Sweep sweep_;
    SystemOptions systemOptions_;
    IterativeOptions iterativeOptions_;
    std::unique_ptr<RadiositySystem> system_;
    std::unique_ptr<IterativeSolver> sweeps_;
    int earlier_ = 0;                 // sweeps on the meshes before the last refinement
    std::vector<StepRecord> history_; // their history
};

} // namespace rad
