#include "core/formfactors/montecarlo.h"

#include "core/base/error.h"
#include "core/display/camera.h"
#include "core/formfactors/formfactor_analytic.h"
#include "core/geometry/tangent_frame.h"

#include <cmath>
#include <cstring>
#include <random>

namespace rad {

point3 uniformPointOn(const Polygon& polygon, double u1, double u2, double u3) {
    // Pick a triangle of the fan by area (u1), then a uniform point in it (u2, u3).
    const auto& v = polygon.vertices;
    double target = u1 * polygon.area, acc = 0;
    size_t f = 1;
    for (; f + 2 < v.size(); ++f) {
        acc += 0.5 * glm::length(glm::cross(v[f] - v[0], v[f + 1] - v[0]));
        if (acc >= target) break;
    }
    double s = std::sqrt(u2);
    return (1 - s) * v[0] + s * (1 - u3) * v[f] + s * u3 * v[f + 1];
}

namespace {

// A seed from the options' seed and the shooter's vertices, so that a row does not depend on
// the order in which rows are asked for.
uint64_t rowSeed(uint64_t seed, const Polygon& shooter) {
    auto mix = [](uint64_t z) { // splitmix64
        z += 0x9e3779b97f4a7c15ull;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    };
    uint64_t h = mix(seed);
    for (const point3& p : shooter.vertices)
        for (int c = 0; c < 3; ++c) {
            uint64_t bits;
            std::memcpy(&bits, &p[c], sizeof bits);
            h = mix(h ^ bits);
        }
    return h;
}

// Casts the rays of one shooter; counts[j] = rays whose first hit is the front of receiver j.
// With `fromPoint`, every ray leaves that point of the shooter's plane (a differential area).
void castRays(const Polygon& shooter, const std::vector<Polygon>& scene,
              const std::vector<char>& ignore, const MonteCarloOptions& options,
              std::vector<long long>& counts, const point3* fromPoint = nullptr) {
    if (options.rays < 1) throw InputError("Monte Carlo needs at least one ray per row");
    counts.assign(scene.size(), 0);
    std::mt19937_64 rng(rowSeed(options.seed, shooter));
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    TangentFrame frame = tangentFrame(shooter.centroid, shooter.normal);
    Bounds b;
    for (auto& p : scene)
        for (auto& v : p.vertices) b.add(v);
    for (auto& v : shooter.vertices) b.add(v);
    const double tMin = 1e-9 * b.diagonal();
    for (long long r = 0; r < options.rays; ++r) {
        // A uniform point of the patch and a cosine-distributed direction (Malley's method).
        double u1 = uniform(rng), u2 = uniform(rng), u3 = uniform(rng);
        point3 o = fromPoint ? *fromPoint : uniformPointOn(shooter, u1, u2, u3);
        double a = uniform(rng), phi = 2 * pi * uniform(rng), s = std::sqrt(a);
        vec3 d =
            s * std::cos(phi) * frame.u + s * std::sin(phi) * frame.v + std::sqrt(1 - a) * frame.n;
        double t;
        int hit = firstHit(scene, o, d, tMin, t, ignore);
        // Only the front of a receiver receives; its back blocks the ray all the same.
        if (hit >= 0 && glm::dot(scene[size_t(hit)].normal, d) < 0) ++counts[size_t(hit)];
    }
}

} // namespace

MonteCarloEstimate monteCarloAreaToArea(const Polygon& from, int fromIndex, int to,
                                        const std::vector<Polygon>& scene,
                                        const MonteCarloOptions& options) {
    std::vector<char> ignore(scene.size(), 0);
    if (fromIndex >= 0 && size_t(fromIndex) < scene.size()) ignore[size_t(fromIndex)] = 1;
    std::vector<long long> counts;
    castRays(from, scene, ignore, options, counts);
    MonteCarloEstimate e;
    e.rays = options.rays;
    e.value = double(counts[size_t(to)]) / double(options.rays);
    e.standardError = std::sqrt(e.value * (1 - e.value) / double(options.rays));
    return e;
}

MonteCarloEstimate monteCarloPointToArea(const point3& at, const vec3& normal, int to,
                                         const std::vector<Polygon>& scene,
                                         const MonteCarloOptions& options) {
    // A tiny square about the point stands for dA: it seeds the generator and gives the frame;
    // every ray leaves the point itself.
    TangentFrame frame = tangentFrame(at, normal);
    const double half = 1e-6;
    Polygon dA; // counter-clockwise about the normal (u x v = n)
    dA.vertices = {at - half * frame.u - half * frame.v, at + half * frame.u - half * frame.v,
                   at + half * frame.u + half * frame.v, at - half * frame.u + half * frame.v};
    dA.init();
    dA.normal = normal;
    dA.centroid = at;
    std::vector<char> ignore(scene.size(), 0);
    std::vector<long long> counts;
    castRays(dA, scene, ignore, options, counts, &at);
    MonteCarloEstimate e;
    e.rays = options.rays;
    e.value = double(counts[size_t(to)]) / double(options.rays);
    e.standardError = std::sqrt(e.value * (1 - e.value) / double(options.rays));
    return e;
}

MonteCarloRow::MonteCarloRow(std::vector<Polygon> receivers, const MonteCarloOptions& options)
    : receivers_(std::move(receivers)), options_(options) {}

MonteCarloRow::MonteCarloRow(const Mesh& mesh, const MonteCarloOptions& options)
    : MonteCarloRow(elementPolygons(mesh), options) {}

void MonteCarloRow::computeRow(const Shooter& shooter, std::vector<double>& row) {
    std::vector<char> ignore(receivers_.size(), 0);
    for (int j : shooter.skipReceivers)
        if (j >= 0 && size_t(j) < ignore.size()) ignore[size_t(j)] = 1;
    std::vector<long long> counts;
    castRays(shooter.polygon, receivers_, ignore, options_, counts);
    row.assign(receivers_.size(), 0.0);
    errors_.assign(receivers_.size(), 0.0);
    const double n = double(options_.rays);
    for (size_t j = 0; j < receivers_.size(); ++j) {
        row[j] = double(counts[j]) / n;
        errors_[j] = std::sqrt(row[j] * (1 - row[j]) / n);
    }
}

} // namespace rad
