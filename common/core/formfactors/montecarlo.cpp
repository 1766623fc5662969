#include "core/formfactors/montecarlo.h"

#include "core/base/error.h"
#include "core/base/parallel_for.h"
#include "core/base/random.h"
#include "core/display/camera.h"
#include "core/formfactors/formfactor_analytic.h"
#include "core/geometry/ray_caster.h"
#include "core/geometry/tangent_frame.h"

#include <cmath>
#include <cstring>
#include <limits>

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
    auto mix = [](uint64_t z) { return splitMix64(z); }; // one step from state z
    uint64_t h = mix(seed);
    for (const point3& p : shooter.vertices)
        for (int c = 0; c < 3; ++c) {
            uint64_t bits;
            std::memcpy(&bits, &p[c], sizeof bits);
            h = mix(h ^ bits);
        }
    return h;
}

// Rays are cast in chunks of this many, each drawing from its own stream of base/random.h
// (streamSeed of the row's seed and the chunk's index), so that the counts are the same on any
// number of threads and with any standard library.
constexpr long long raysPerChunk = 1 << 14;

// Casts the rays of one shooter through the Embree caster built over `scene`;
// counts[j] = rays whose first hit (past the ignored polygons) is the front of receiver j.
// With `fromPoint`, every ray leaves that point of the shooter's plane (a differential area).
void castRays(const Polygon& shooter, const std::vector<Polygon>& scene, const RayCaster& caster,
              const std::vector<char>& ignore, const MonteCarloOptions& options,
              std::vector<long long>& counts, const point3* fromPoint = nullptr) {
    if (options.rays < 1) throw InputError("Monte Carlo needs at least one ray per row");
    counts.assign(scene.size(), 0);
    const uint64_t seed = rowSeed(options.seed, shooter);
    const TangentFrame frame = tangentFrame(shooter.centroid, shooter.normal);
    Bounds b;
    for (auto& p : scene)
        for (auto& v : p.vertices) b.add(v);
    for (auto& v : shooter.vertices) b.add(v);
    // As the scene's own ray tests: a start past 1e-9 of the diagonal, so that a ray leaving a
    // point near an edge still meets the face on the other side of it. Embree works in float: a
    // hit on a polygon whose plane holds the start (a coplanar neighbour met again at t ~ 0) is
    // passed through like the ignored ones.
    const double tMin = 1e-9 * b.diagonal(), planeTol = 1e-6 * b.diagonal();
    const double tMax = std::numeric_limits<double>::infinity();
    const size_t chunks = size_t((options.rays + raysPerChunk - 1) / raysPerChunk);
    std::vector<std::vector<std::pair<int, long long>>> found(chunks);
    parallelFor(
        chunks,
        [&](size_t c) {
            std::uint64_t state = streamSeed(seed, c); // the same numbers on any library
            auto uniform = [&state] { return uniform01(state); };
            std::vector<long long> local(scene.size(), 0);
            const long long begin = (long long)c * raysPerChunk;
            const long long end = std::min(options.rays, begin + raysPerChunk);
            for (long long r = begin; r < end; ++r) {
                // A uniform point of the patch and a cosine-distributed direction (Malley)
                const double u1 = uniform(), u2 = uniform(), u3 = uniform();
                const point3 o = fromPoint ? *fromPoint : uniformPointOn(shooter, u1, u2, u3);
                const double u4 = uniform(), u5 = uniform();
                const vec3 d = cosineDirection(frame.n, frame.u, frame.v, u4, u5);
                auto skipped = [&](int j) {
                    const Polygon& p = scene[size_t(j)];
                    return ignore[size_t(j)] ||
                           (std::fabs(glm::dot(p.normal, shooter.normal)) > 1 - 1e-9 &&
                            std::fabs(glm::dot(p.normal, o - p.vertices[0])) < planeTol);
                };
                auto hit = caster.intersect(o, d, tMin, tMax);
                // Ignored polygons (the shooter's own elements) are passed through
                for (int k = 0; hit && skipped(hit->polygon) && k < 64; ++k)
                    hit = caster.intersect(o, d, hit->t, tMax, hit->polygon);
                if (!hit || skipped(hit->polygon)) continue;
                // Only the front of a receiver receives; its back blocks the ray all the same.
                if (glm::dot(scene[size_t(hit->polygon)].normal, d) < 0)
                    ++local[size_t(hit->polygon)];
            }
            for (size_t j = 0; j < local.size(); ++j)
                if (local[j] > 0) found[c].emplace_back(int(j), local[j]);
        },
        1);
    for (const auto& list : found)
        for (const auto& [j, n] : list) counts[size_t(j)] += n;
}

} // namespace

MonteCarloEstimate monteCarloAreaToArea(const Polygon& from, int fromIndex, int to,
                                        const std::vector<Polygon>& scene,
                                        const MonteCarloOptions& options) {
    std::vector<char> ignore(scene.size(), 0);
    if (fromIndex >= 0 && size_t(fromIndex) < scene.size()) ignore[size_t(fromIndex)] = 1;
    std::vector<long long> counts;
    castRays(from, scene, RayCaster(scene), ignore, options, counts);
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
    castRays(dA, scene, RayCaster(scene), ignore, options, counts, &at);
    MonteCarloEstimate e;
    e.rays = options.rays;
    e.value = double(counts[size_t(to)]) / double(options.rays);
    e.standardError = std::sqrt(e.value * (1 - e.value) / double(options.rays));
    return e;
}

MonteCarloRow::MonteCarloRow(std::vector<Polygon> receivers, const MonteCarloOptions& options)
    : receivers_(std::move(receivers)), options_(options),
      caster_(std::make_unique<RayCaster>(receivers_)) {}

MonteCarloRow::~MonteCarloRow() = default;

MonteCarloRow::MonteCarloRow(const Mesh& mesh, const MonteCarloOptions& options)
    : MonteCarloRow(elementPolygons(mesh), options) {}

void MonteCarloRow::computeRow(const Shooter& shooter, std::vector<double>& row) {
    std::vector<char> ignore(receivers_.size(), 0);
    for (int j : shooter.skipReceivers)
        if (j >= 0 && size_t(j) < ignore.size()) ignore[size_t(j)] = 1;
    std::vector<long long> counts;
    castRays(shooter.polygon, receivers_, *caster_, ignore, options_, counts);
    row.assign(receivers_.size(), 0.0);
    errors_.assign(receivers_.size(), 0.0);
    const double n = double(options_.rays);
    for (size_t j = 0; j < receivers_.size(); ++j) {
        row[j] = double(counts[j]) / n;
        errors_[j] = std::sqrt(row[j] * (1 - row[j]) / n);
    }
}

} // namespace rad
