#include "core/solvers/progressive.h"

#include "core/base/error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rad {

namespace {
double bandSum(const Rgb& c) {
    return c.r + c.g + c.b;
}
} // namespace

ProgressiveSolver::ProgressiveSolver(const Mesh& mesh, FormFactorRow& rows,
                                     ProgressiveOptions options)
    : mesh_(mesh), rows_(&rows), options_(options) {
    if (rows.receiverCount() != mesh.elements.size())
        throw std::logic_error(std::string("the form-factor source '") + rows.name() + "' has " +
                               std::to_string(rows.receiverCount()) + " receivers, the mesh " +
                               std::to_string(mesh.elements.size()) + " elements");
    // B and dB start at E
    for (auto& e : mesh.elements) {
        B_.push_back(mesh.emission(e));
        dB_.push_back(mesh.emission(e));
        emittedSum_ += bandSum(mesh.emission(e)) * e.area;
    }
    shotB_.assign(mesh.patches.size(), Rgb(0.0));
}

double ProgressiveSolver::patchUnshotPower(int p) const {
    double power = 0;
    for (int e : mesh_.patches[size_t(p)].elements)
        power += bandSum(dB_[size_t(e)]) * mesh_.elements[size_t(e)].area;
    return power;
}

double ProgressiveSolver::patchReceivedPower(int p) const {
    double power = 0;
    for (int e : mesh_.patches[size_t(p)].elements) {
        const Element& el = mesh_.elements[size_t(e)];
        power += bandSum(B_[size_t(e)] - mesh_.emission(el)) * el.area;
    }
    return power;
}

int ProgressiveSolver::nextShooter() const {
    const int n = int(mesh_.patches.size());
    if (options_.order == ShootingOrder::Sequential) {
        for (int k = 1; k <= n; ++k) {
            int p = (lastSequential_ + k) % n;
            if (patchUnshotPower(p) > 0) return p;
        }
        return -1;
    }
    // The patch with the largest unshot power dB A
    int best = -1;
    double most = 0;
    for (int p = 0; p < n; ++p)
        if (double u = patchUnshotPower(p); u > most) most = u, best = p;
    return best;
}

std::vector<SamplePoint> ProgressiveSolver::shootingPoints(int p) const {
    // Shoot from where the patch's unshot energy is. A patch is lit unevenly (a floor patch half
    // under a block is dark on that half); shooting from its plain centre would send the lit
    // half's energy from a point that may be inside the block. So each sample point is weighted
    // by the unshot power of the element it falls in (k = 1: the energy-weighted centroid).
    const Patch& patch = mesh_.patches[size_t(p)];
    if (patch.elements.size() < 2) return {};
    auto power = [&](int e) {
        const Rgb& d = dB_[size_t(e)];
        return (d.r + d.g + d.b) * mesh_.elements[size_t(e)].area;
    };
    double total = 0;
    point3 centroid{0, 0, 0};
    for (int e : patch.elements)
        total += power(e), centroid += power(e) * mesh_.elements[size_t(e)].centre;
    if (!(total > 0)) return {};
    if (options_.samples <= 1) return {{centroid / total, 1.0}};
    std::vector<SamplePoint> points = samplePoints(patch.polygon, options_.samples);
    double sum = 0;
    for (SamplePoint& s : points) {
        // The element holding the point: the one whose centre is nearest (elements of a patch
        // form a grid).
        int nearest = patch.elements[0];
        double best = 1e300;
        for (int e : patch.elements)
            if (double d = glm::length(mesh_.elements[size_t(e)].centre - s.position); d < best)
                best = d, nearest = e;
        s.weight *= power(nearest) / mesh_.elements[size_t(nearest)].area;
        sum += s.weight;
    }
    if (!(sum > 0)) return {};
    for (SamplePoint& s : points) s.weight /= sum;
    return points;
}

int ProgressiveSolver::shoot() {
    const int p = nextShooter();
    if (p < 0) return -1;
    const Patch& patch = mesh_.patches[size_t(p)];
    // The patch's unshot radiosity: the area-weighted mean of its elements' dB
    Rgb dBp{0, 0, 0};
    for (int e : patch.elements) dBp += dB_[size_t(e)] * mesh_.elements[size_t(e)].area;
    dBp /= patch.polygon.area;
    // One row of form factors from the patch to every element
    Shooter shooter{patch.polygon, options_.samples, patch.elements, shootingPoints(p)};
    std::vector<Rgb> shot; // what the patch's elements shoot now
    for (int e : patch.elements) {
        shooter.elementPower.push_back(bandSum(dB_[size_t(e)]) * mesh_.elements[size_t(e)].area);
        shot.push_back(dB_[size_t(e)]);
    }
    rows_->computeRow(shooter, row_);
    // Shoot: every element receives dB_p F_pj A_p / A_j and reflects rho_j of it
    const double m2 = mesh_.squareMetresPerUnit();
    for (size_t j = 0; j < mesh_.elements.size(); ++j) {
        const double f = row_[j];
        if (f == 0) continue;
        const Element& e = mesh_.elements[j];
        const Rgb arriving = dBp * (f * patch.polygon.area / e.area); // irradiance, W/m²
        const Rgb dR = mesh_.rho(e) * arriving;
        dB_[j] += dR;
        B_[j] += dR;
        absorbed_ += (Rgb(1.0) - mesh_.rho(e)) * arriving * (e.area * m2);
    }
    // The patch has shot all it had (what it sent itself, by way of a mirror, is left to shoot)
    for (size_t k = 0; k < patch.elements.size(); ++k) {
        Rgb& d = dB_[size_t(patch.elements[k])];
        d = glm::max(d - shot[k], Rgb(0.0));
    }
    shotB_[size_t(p)] += dBp;
    lastSequential_ = p;
    history_.add({shots() + 1, p, unshotFraction()});
    if (shotCount_.size() < mesh_.patches.size()) shotCount_.resize(mesh_.patches.size(), 0);
    repeatShots_ += shotCount_[size_t(p)]++ > 0;
    return p;
}

double estimatedShots(const Mesh& mesh, double stopFraction) {
    Rgb weighted(0.0);
    double area = 0;
    for (const Element& e : mesh.elements) {
        weighted += mesh.rho(e) * e.area;
        area += e.area;
    }
    if (area <= 0 || !(stopFraction > 0 && stopFraction < 1)) return 0;
    double bounces = 1;
    for (int c = 0; c < 3; ++c) {
        const double rho = weighted[c] / area;
        if (rho <= 0) continue;
        bounces = std::max(bounces, rho < 1 ? std::log(stopFraction) / std::log(rho)
                                            : std::numeric_limits<double>::infinity());
    }
    return bounces * double(mesh.patches.size());
}

double ProgressiveSolver::unshotFraction() const {
    if (emittedSum_ <= 0) return 0;
    double unshot = 0;
    for (size_t j = 0; j < dB_.size(); ++j) unshot += bandSum(dB_[j]) * mesh_.elements[j].area;
    return unshot / emittedSum_;
}

bool ProgressiveSolver::converged() const {
    return unshotFraction() < options_.stopFraction;
}

int ProgressiveSolver::solve(const ProgressCallback& progress) {
    int done = 0;
    while (!converged() && shots() < options_.maxShots) {
        if (shoot() < 0) break;
        ++done;
        if (progress && (done & 7) == 0)
            progress({"progressive", size_t(shots()), size_t(options_.maxShots), unshotFraction()});
    }
    if (progress)
        progress({"progressive", size_t(shots()), size_t(options_.maxShots), unshotFraction()});
    return done;
}

std::vector<StepRecord> ProgressiveSolver::stepHistory() const {
    std::vector<StepRecord> out;
    for (const ShotRecord& h : history_.records())
        out.push_back({h.shot, h.patch, h.unshotFraction});
    return out;
}

Rgb ProgressiveSolver::ambient() const {
    // Ambient = R x (area-weighted mean unshot radiosity), R = 1 / (1 - area-weighted mean rho)
    Rgb unshot{0, 0, 0}, rho{0, 0, 0};
    double area = 0;
    for (size_t j = 0; j < dB_.size(); ++j) {
        const Element& e = mesh_.elements[j];
        unshot += dB_[j] * e.area;
        rho += mesh_.rho(e) * e.area;
        area += e.area;
    }
    if (area <= 0) return Rgb(0.0);
    const Rgb meanRho = rho / area;
    return (unshot / area) / (Rgb(1.0) - meanRho);
}

std::vector<Radiosity> ProgressiveSolver::displayRadiosity() const {
    const Rgb a = ambient();
    std::vector<Radiosity> out(B_.size());
    for (size_t j = 0; j < B_.size(); ++j) out[j] = B_[j] + mesh_.rho(mesh_.elements[j]) * a;
    return out;
}

EnergyBalance ProgressiveSolver::energy() const {
    EnergyBalance e;
    const double m2 = mesh_.squareMetresPerUnit();
    for (size_t j = 0; j < dB_.size(); ++j) {
        const Element& el = mesh_.elements[j];
        e.emitted += mesh_.emission(el) * (el.area * m2);
        e.unshot += dB_[j] * (el.area * m2);
    }
    e.absorbed = absorbed_;
    return e;
}

void ProgressiveSolver::refine(const Refinement& refinement, FormFactorRow& rows,
                               const ProgressCallback& progress) {
    beginRefine(refinement, rows);
    const size_t total = pending_.size();
    while (refineStep(16) > 0)
        if (progress) progress({"regather", pendingDone_, total, unshotFraction()});
    if (progress && total > 0) progress({"regather", total, total, unshotFraction()});
}

void ProgressiveSolver::beginRefine(const Refinement& refinement, FormFactorRow& rows) {
    rows_ = &rows;
    const size_t n = mesh_.elements.size();
    if (rows.receiverCount() != n)
        throw std::logic_error(std::string("the form-factor source '") + rows.name() + "' has " +
                               std::to_string(rows.receiverCount()) +
                               " receivers, the refined mesh " + std::to_string(n) + " elements");
    // New elements inherit their parent's unshot radiosity
    B_.resize(n), dB_.resize(n);
    for (size_t j = 0; j < n; ++j) {
        const int parent = refinement.parentOf[j];
        if (parent != int(j)) B_[j] = B_[size_t(parent)], dB_[j] = dB_[size_t(parent)];
    }
    pending_ = refinement.changed;
    pendingDone_ = 0;
}

size_t ProgressiveSolver::refineStep(size_t count) {
    // Each new element gathers from the patches: B_e = E_e + rho_e sum_p F_ep Bshot_p
    const size_t n = mesh_.elements.size();
    for (size_t k = 0; k < count && pendingDone_ < pending_.size(); ++k) {
        const int e = pending_[pendingDone_++];
        const Element& el = mesh_.elements[size_t(e)];
        Shooter shooter{mesh_.elementPolygon(e), options_.samples, {e}, {}};
        rows_->computeRow(shooter, row_);
        Rgb gathered{0, 0, 0};
        for (size_t j = 0; j < n; ++j)
            if (row_[j] != 0) gathered += row_[j] * shotB_[size_t(mesh_.elements[j].patch)];
        B_[size_t(e)] = mesh_.emission(el) + mesh_.rho(el) * gathered;
    }
    if (pendingDone_ == pending_.size()) stopRefine();
    return refineRowsLeft();
}

} // namespace rad
