// Progressive refinement (course step 9; Cohen, Chen, Wallace & Greenberg 1988): no matrix.
// Two arrays, B (radiosity so far) and dB (received but not yet shot), both start at E. Each
// step picks a patch, computes its one row of form factors to every element, and shoots:
//   dR = rho_j dB_p F_pj A_p / A_j ;   dB_j += dR ;   B_j += dR ;   then dB_p = 0.
// Patches shoot, elements receive. One shot is one step (core/solvers/solver.h), so a demo can
// shoot once per frame.
#pragma once

#include "core/solvers/bounded_history.h"
#include "core/solvers/solver.h"

#include <vector>

namespace rad {

enum class ShootingOrder {
    LargestUnshot, // the patch with the most unshot power dB A (fastest)
    Sequential,    // patches in turn, skipping those with nothing to shoot (to compare)
};

struct ProgressiveOptions {
    ShootingOrder order = ShootingOrder::LargestUnshot; // which patch shoots next
    double stopFraction = 0.01; // converged when the unshot power < this fraction of the emitted
    int maxShots = 1000000;     // and never more shots than this
    int samples = 1;            // k x k points on the shooting patch for its row
};

// How many shots progressive refinement needs, estimated before shooting, for a closed room
// (an open one loses light and needs fewer): each bounce keeps the area-weighted mean rho of
// what arrives, so the unshot fraction falls as rho^k after k bounces, and a bounce is about one
// shot of every patch: shots = patches x ln(stopFraction) / ln(rho), the slowest band. Infinite
// when some band reflects everything (rho = 1 is refused when the scene is read).
double estimatedShots(const Mesh& mesh, double stopFraction);

// One line of the history: after shot `shot`, patch `patch` shot, the unshot fraction left.
struct ShotRecord {
    int shot = 0;
    int patch = -1;
    double unshotFraction = 0;
};

class ProgressiveSolver : public Solver {
  public:
    // `rows` has one receiver per element of `mesh`; both must outlive the solver.
    ProgressiveSolver(const Mesh& mesh, FormFactorRow& rows, ProgressiveOptions options = {});

    int nextShooter() const; // the patch that would shoot next, -1 when nothing is left
    int shoot();             // one shot; returns the patch that shot, or -1
    bool converged() const override;
    // Shoots until converged or maxShots; returns the number of shots done by this call.
    int solve(const ProgressCallback& progress = {}) override;

    const std::vector<Radiosity>& radiosity() const override { return B_; } // per element, W/m²
    const std::vector<Radiosity>& unshotRadiosity() const { return dB_; }
    double patchUnshotPower(int p) const; // patch p's unshot dB A, summed over bands (scene units)
    double patchReceivedPower(int p) const; // patch p's (B - E) A so far, summed over bands
    // Shots by a patch that had shot before (it shoots again what it received since): the cost
    // of shooting in turn rather than all at once.
    int repeatShots() const { return repeatShots_; }
    // The ambient term (Cohen et al. 1988): the unshot radiosity spread evenly, reflected
    // 1/(1 - mean rho) times. For display while converging, never added to the solution.
    Rgb ambient() const;
    std::vector<Radiosity> displayRadiosity() const override; // B_j + rho_j x ambient
    double unshotFraction() const;                            // unshot power / emitted power
    EnergyBalance energy() const override;                    // watts per band, after every shot
    int shots() const { return int(history_.steps()); }
    const std::vector<ShotRecord>& history() const { return history_.records(); }
    const ProgressiveOptions& options() const { return options_; }

    // The solver's interface (core/solvers/solver.h): a step is a shot, the measure the unshot
    // fraction.
    const char* method() const override { return "progressive"; }
    bool step() override { return shoot() >= 0; }
    int iterations() const override { return shots(); }
    double measure() const override { return unshotFraction(); }
    std::vector<StepRecord> stepHistory() const override;

    // Adaptive subdivision: after subdivide(mesh, ...) split elements, continue on the refined
    // mesh. New elements inherit dB from their parent (the patches' unshot power is kept) and
    // gather B from every patch's radiosity shot so far, one row from each new element
    // (B_e = E_e + rho_e sum_p F_ep Bshot_p). `rows` is the source for the refined mesh.
    void refine(const Refinement& refinement, FormFactorRow& rows,
                const ProgressCallback& progress = {}) override;
    // The same in pieces: one row per new element, `count` at a time (core/solvers/solver.h).
    void beginRefine(const Refinement& refinement, FormFactorRow& rows) override;
    size_t refineStep(size_t count) override;
    size_t refineRowsLeft() const override { return pending_.size() - pendingDone_; }
    void stopRefine() override { pending_.clear(), pendingDone_ = 0; }

  private:
    std::vector<SamplePoint> shootingPoints(int p) const; // where patch p's unshot energy is
    const Mesh& mesh_;
    FormFactorRow* rows_;
    ProgressiveOptions options_;
    std::vector<Radiosity> B_, dB_;
    std::vector<Radiosity> shotB_; // per patch: the radiosity it has shot so far
    Rgb absorbed_{0, 0, 0};        // watts
    double emittedSum_ = 0;        // sum over bands of E A, scene units
    int lastSequential_ = -1;
    BoundedHistory<ShotRecord> history_; // at most BoundedHistory::maxRecords lines
    std::vector<double> row_;
    std::vector<int> shotCount_; // shots per patch
    int repeatShots_ = 0;
    std::vector<int> pending_; // elements of the refinement still to gather, from pendingDone_
    size_t pendingDone_ = 0;
};

} // namespace rad
