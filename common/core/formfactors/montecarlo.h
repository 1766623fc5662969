// The Monte-Carlo reference *with* occlusion (course step 1's quadruple integral, estimated):
// rays leave uniformly distributed points of the sending patch in cosine-distributed
// directions; the fraction whose first hit is the front of patch j estimates F_ij. Each ray is
// a Bernoulli trial, so the estimate's standard error is sqrt(F (1 - F) / N). Visibility is
// cast against every polygon of the scene (both sides block) through the suite's Embree caster
// (core/geometry/ray_caster.h), on every core. Seeded and reproducible: the rays are drawn in
// fixed chunks, each with its own generator, whatever the number of threads.
#pragma once

#include "core/formfactors/formfactor_row.h"
#include "core/geometry/polygon.h"
#include "core/mesh/mesh.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace rad {

class RayCaster;

struct MonteCarloEstimate {
    double value = 0;         // the estimate of F
    double standardError = 0; // one standard deviation of the estimate
    long long rays = 0;       // rays cast
};

struct MonteCarloOptions {
    long long rays = 1000000; // rays per row (per sending patch)
    uint64_t seed = 1;        // with the shooter's vertices, seeds the row's generator
};

// A uniformly distributed point of a convex polygon, from two uniform numbers in [0, 1).
point3 uniformPointOn(const Polygon& polygon, double u1, double u2, double u3);

// F(from -> scene[to]) with occlusion by every polygon of `scene`. `from` may itself be in the
// scene (pass its index as fromIndex so that it is not hit-tested; -1 if it is not there).
MonteCarloEstimate monteCarloAreaToArea(const Polygon& from, int fromIndex, int to,
                                        const std::vector<Polygon>& scene,
                                        const MonteCarloOptions& options = {});

// F(dA -> scene[to]) from the differential area at `at` facing the unit `normal`, with occlusion
// by every polygon of `scene`: cosine-distributed rays from the point, the fraction whose first
// hit is the front of scene[to]. What one hemicube at `at` estimates, with the ray count's error
// instead of the cells' aliasing.
MonteCarloEstimate monteCarloPointToArea(const point3& at, const vec3& normal, int to,
                                         const std::vector<Polygon>& scene,
                                         const MonteCarloOptions& options = {});

// The Monte-Carlo row: one batch of rays per shooter; the receivers are also the occluders.
// The shooter's own receivers (skipReceivers) are neither hit nor counted. Shooter::samples is
// not used (the estimate is area-to-area).
class MonteCarloRow : public FormFactorRow {
  public:
    MonteCarloRow(std::vector<Polygon> receivers, const MonteCarloOptions& options = {});
    MonteCarloRow(const Mesh& mesh, const MonteCarloOptions& options = {});
    ~MonteCarloRow() override;

    size_t receiverCount() const override { return receivers_.size(); }
    void computeRow(const Shooter& shooter, std::vector<double>& row) override;
    const char* name() const override { return "montecarlo"; }
    // The standard error of each entry of the last row.
    const std::vector<double>& standardErrors() const { return errors_; }

  private:
    std::vector<Polygon> receivers_;
    MonteCarloOptions options_;
    std::unique_ptr<RayCaster> caster_; // over the receivers, built once
    std::vector<double> errors_;
};

} // namespace rad
