// Jacobi on the full system: every element gathers from the previous sweep's values only,
//   B_i(k+1) = E_i + rho_i sum_j F_ij B_j(k)
// (a sweep is one multiplication by F). Kept to compare with Gauss-Seidel; the rest (start,
// residual, history, stopping) is core/solvers/iterative_solver.h.
#pragma once

#include "core/solvers/iterative_solver.h"

namespace rad {

class Jacobi : public IterativeSolver {
  public:
    // Starts from B = E.
    explicit Jacobi(const RadiositySystem& system, IterativeOptions options = {})
        : IterativeSolver(system, options, "jacobi") {}

  protected:
    void update(std::vector<Radiosity>& B) const override;
};

} // namespace rad
