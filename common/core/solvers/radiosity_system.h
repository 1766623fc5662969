// The full radiosity system (course step 7): one row of form factors per element, stored, so
//   B_i - rho_i sum_j F_ij B_j = E_i      (one system per colour band)
// can be solved by Jacobi or Gauss-Seidel. F costs n² numbers: the memory is estimated first and
// the assembly refused above a limit (progressive refinement needs no matrix).
#pragma once

#include "core/formfactors/formfactor_row.h"
#include "core/mesh/mesh.h"
#include "core/solvers/energy_balance.h"
#include "core/solvers/solver_progress.h"

#include <cstdint>
#include <string>
#include <vector>

namespace rad {

struct SystemOptions {
    int samples = 1;                        // k x k points on each element for its row
    std::uint64_t memoryLimit = 1ull << 30; // bytes the matrix may take (1 GiB)
    std::string raiseHint =
        "raise the limit"; // how the user raises it (a command names its option)
};

// When an iterative solver (Jacobi, Gauss-Seidel) stops.
struct IterativeOptions {
    double tolerance = 1e-6;  // stop when the relative residual falls below this
    int maxIterations = 1000; // and never sweep more than this
};

// One line of an iterative solver's history: after sweep `iteration`, the relative residual.
struct IterationRecord {
    int iteration = 0;
    double residual = 0;
};

// Bytes the matrix of n elements takes (n² single-precision form factors).
std::uint64_t matrixBytes(size_t elementCount);
// Throws InputError, giving the bytes needed and suggesting progressive refinement, when the
// matrix of n elements would exceed options.memoryLimit.
void checkMatrixMemory(size_t elementCount, const SystemOptions& options);
// The same for `need` bytes of some matrix, `what` naming it ("the form-factor matrix of ...").
void checkMatrixBytes(std::uint64_t need, const std::string& what, const SystemOptions& options);

class RadiositySystem {
  public:
    // Assembles F row by row, one row per element (the element shoots at all elements), and
    // reports each row to `progress`. Throws InputError when the matrix would exceed the limit.
    RadiositySystem(const Mesh& mesh, FormFactorRow& rows, const SystemOptions& options = {},
                    const ProgressCallback& progress = {});

    size_t size() const { return n_; }
    float formFactor(size_t i, size_t j) const { return F_[i * n_ + j]; } // F_ij, i -> j
    const float* row(size_t i) const { return &F_[i * n_]; }
    const Rgb& rho(size_t i) const { return rho_[i]; }
    const Rgb& emission(size_t i) const { return E_[i]; }
    double area(size_t i) const { return area_[i]; }
    const std::vector<Rgb>& emission() const { return E_; }

    // Gather: H_i = sum_j F_ij B_j (the radiosity arriving at i, per band).
    Rgb gather(size_t i, const std::vector<Radiosity>& B) const;
    // The residual r = E + rho H - B, as the largest |r| over elements relative to the largest
    // |B|, per band, the worst band returned (0 when B is all zero).
    double relativeResidual(const std::vector<Radiosity>& B) const;
    // Emitted, absorbed and residual power of a solution, in watts.
    EnergyBalance energy(const std::vector<Radiosity>& B) const;

  private:
    size_t n_ = 0;
    std::vector<float> F_; // row-major n x n
    std::vector<Rgb> rho_, E_;
    std::vector<double> area_;
    double squareMetresPerUnit_ = 1;
};

// What the course says of F, measured on an assembled matrix: the rows sum to at most 1 (to 1
// in a closed scene), F_ii = 0 for a plane element, and reciprocity A_i F_ij = A_j F_ji.
struct FormFactorChecks {
    double meanRowSum = 0;        // mean over i of sum_j F_ij
    double largestSelf = 0;       // the largest F_ii: 0 by construction, as the assembly writes
                                  // F_ii = 0 (a plane element does not see itself); the course's
                                  // statement shown by demo 7, not a measurement of the rows
    double medianReciprocity = 0; // median over pairs i < j seen either way of
                                  // |A_i F_ij - A_j F_ji| / max(A_i F_ij, A_j F_ji)
};
FormFactorChecks checkFormFactors(const RadiositySystem& system);

} // namespace rad
