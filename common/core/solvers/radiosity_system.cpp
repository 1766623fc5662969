#include "core/solvers/radiosity_system.h"

#include "core/base/error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rad {

std::uint64_t matrixBytes(size_t elementCount) {
    return std::uint64_t(elementCount) * std::uint64_t(elementCount) * sizeof(float);
}

namespace {
std::string humanBytes(std::uint64_t bytes) {
    char buf[64];
    if (bytes >= (1ull << 30))
        std::snprintf(buf, sizeof buf, "%.2f GiB", double(bytes) / double(1ull << 30));
    else
        std::snprintf(buf, sizeof buf, "%.1f MiB", double(bytes) / double(1ull << 20));
    return buf;
}
} // namespace

void checkMatrixMemory(size_t n, const SystemOptions& options) {
    SystemOptions hinted = options;
    hinted.raiseHint +=
        ", use fewer elements, or use progressive refinement, which stores no matrix";
    checkMatrixBytes(matrixBytes(n),
                     "the full form-factor matrix of " + std::to_string(n) + " elements", hinted);
}

void checkMatrixBytes(std::uint64_t need, const std::string& what, const SystemOptions& options) {
    if (need > options.memoryLimit)
        throw InputError(what + " needs " + std::to_string(need) + " bytes (" + humanBytes(need) +
                         "), above the limit of " + std::to_string(options.memoryLimit) +
                         " bytes (" + humanBytes(options.memoryLimit) + "): " + options.raiseHint);
}

RadiositySystem::RadiositySystem(const Mesh& mesh, FormFactorRow& rows,
                                 const SystemOptions& options, const ProgressCallback& progress)
    : n_(mesh.elements.size()), squareMetresPerUnit_(mesh.squareMetresPerUnit()) {
    // Estimate the matrix memory before allocating it
    checkMatrixMemory(n_, options);
    const std::uint64_t need = matrixBytes(n_);
    if (rows.receiverCount() != n_)
        throw InputError(std::string("the form-factor source '") + rows.name() + "' has " +
                         std::to_string(rows.receiverCount()) + " receivers, the mesh " +
                         std::to_string(n_) + " elements");
    F_.assign(size_t(need / sizeof(float)), 0.0f);
    for (auto& e : mesh.elements) {
        rho_.push_back(mesh.rho(e));
        E_.push_back(mesh.emission(e));
        area_.push_back(e.area);
    }
    // One row per element: the element shoots, every element receives
    std::vector<double> row;
    for (size_t i = 0; i < n_; ++i) {
        Shooter shooter;
        shooter.polygon = mesh.elementPolygon(int(i));
        shooter.samples = options.samples;
        shooter.skipReceivers = {int(i)};
        rows.computeRow(shooter, row);
        float* out = &F_[i * n_];
        for (size_t j = 0; j < n_; ++j) out[j] = j == i ? 0.0f : float(row[j]);
        if (progress && (i + 1 == n_ || (i & 15) == 0)) progress({"matrix", i + 1, n_, 0.0});
    }
}

Rgb RadiositySystem::gather(size_t i, const std::vector<Radiosity>& B) const {
    const float* f = row(i);
    double r = 0, g = 0, b = 0;
    for (size_t j = 0; j < n_; ++j) {
        const double fij = f[j];
        r += fij * B[j].r, g += fij * B[j].g, b += fij * B[j].b;
    }
    return {r, g, b};
}

double RadiositySystem::relativeResidual(const std::vector<Radiosity>& B) const {
    Rgb worstR{0, 0, 0}, largestB{0, 0, 0};
    for (size_t i = 0; i < n_; ++i) {
        Rgb r = E_[i] + rho_[i] * gather(i, B) - B[i];
        worstR = glm::max(worstR, glm::abs(r));
        largestB = glm::max(largestB, glm::abs(B[i]));
    }
    double worst = 0;
    for (int c = 0; c < 3; ++c)
        if (largestB[c] > 0) worst = std::max(worst, worstR[c] / largestB[c]);
    return worst;
}

EnergyBalance RadiositySystem::energy(const std::vector<Radiosity>& B) const {
    EnergyBalance e;
    for (size_t i = 0; i < n_; ++i) {
        const double a = area_[i] * squareMetresPerUnit_;
        const Rgb H = gather(i, B);
        e.emitted += E_[i] * a;
        e.absorbed += (Rgb(1.0) - rho_[i]) * H * a;
        e.unshot += (E_[i] + rho_[i] * H - B[i]) * a;
    }
    return e;
}

FormFactorChecks checkFormFactors(const RadiositySystem& system) {
    FormFactorChecks c;
    const size_t n = system.size();
    std::vector<double> gaps;
    for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j < n; ++j) {
            const double f = system.formFactor(i, j);
            c.meanRowSum += f / double(n);
            if (i == j) c.largestSelf = std::max(c.largestSelf, f);
            const double a = system.area(i) * f, b = system.area(j) * system.formFactor(j, i);
            if (j > i && std::max(a, b) > 0) gaps.push_back(std::abs(a - b) / std::max(a, b));
        }
    if (!gaps.empty()) {
        std::nth_element(gaps.begin(), gaps.begin() + long(gaps.size() / 2), gaps.end());
        c.medianReciprocity = gaps[gaps.size() / 2];
    }
    return c;
}

} // namespace rad
