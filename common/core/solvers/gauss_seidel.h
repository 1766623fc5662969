// Gauss-Seidel on the full system (course step 7): sweep the elements in order, each taking
//   B_i = E_i + rho_i sum_j F_ij B_j
// with the newest values of the others (those already updated in this sweep), per colour band.
// It needs fewer sweeps than Jacobi for the same residual. The rest (start, residual, history,
// stopping) is core/solvers/iterative_solver.h.
#pragma once

#include "core/solvers/iterative_solver.h"

namespace rad {

class GaussSeidel : public IterativeSolver {
  public:
    // Starts from B = E.
    explicit GaussSeidel(const RadiositySystem& system, IterativeOptions options = {})
        : IterativeSolver(system, options, "gauss-seidel") {}

  protected:
    void update(std::vector<Radiosity>& B) const override;
};

} // namespace rad
