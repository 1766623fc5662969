// The two ray-casting backends side by side (docs/BENCHMARKS.md, "Ray casting backends"): the
// suite's own BVH (core/geometry/bvh.h) and RayCaster (Embree, or the BVH again in a build with
// RAD_RAY_BACKEND=bvh), on the same rays in the same run, one thread. Scenes (first argument):
//   0  the Cornell box, its 24 polygons;
//   1  cathedral:24, its 2 278 polygons;
//   2  cathedral:6 meshed at 0.5 m, 30 420 elements: a caster as the final gather builds one.
// Second argument: 0 nearest hit (rays from random points of random polygons, which they ignore,
// in random directions), 1 occluded (segments between points of two polygons not in one plane,
// both ignored).
// Counters: rays_per_s (wall clock), rays_per_cpu_s (the process's CPU time: steadier on a
// loaded machine, the same on an idle one, for one thread), hit (the fraction that hit or were
// blocked: the same for both backends), build_ms (the caster's construction).
#include "core/geometry/bvh.h"
#include "core/geometry/ray_caster.h"
#include "core/mesh/mesh.h"
#include "core/scene/builtin_scenes.h"
#include "core/scene/large_scenes.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <random>

using namespace rad;

namespace {

double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

const std::vector<Polygon>& scenePolys(int which) {
    static std::vector<Polygon> cache[3];
    auto& polys = cache[which];
    if (polys.empty()) {
        if (which == 0) polys = scenePolygons(cornellBox()).polygons;
        if (which == 1) polys = scenePolygons(cathedral(24)).polygons;
        if (which == 2) {
            const Mesh mesh = meshScene(cathedral(6), {0, 0.5});
            for (size_t e = 0; e < mesh.elements.size(); ++e)
                polys.push_back(mesh.elementPolygon(int(e)));
        }
    }
    return polys;
}

struct Rays {
    std::vector<point3> o;
    std::vector<vec3> d;
    std::vector<int> from, to;
};

point3 pointOn(const Polygon& p, std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(0, 1);
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    return p.vertices[0] + a * (p.vertices[1] - p.vertices[0]) +
           b * (p.vertices[2] - p.vertices[0]);
}

// A segment between two polygons of one plane runs inside it, where every polygon of that plane
// is met edge-on: a case no caller casts (such polygons exchange no light), left out.
bool coplanar(const Polygon& a, const Polygon& b) {
    return std::fabs(glm::dot(a.normal, b.normal)) > 1 - 1e-9 &&
           std::fabs(glm::dot(a.normal, b.vertices[0] - a.vertices[0])) < 1e-9;
}

// The same 2^20 rays for both backends: the seed depends on the case only.
const Rays& rays(int which, bool segments) {
    static Rays cache[3][2];
    Rays& r = cache[which][segments];
    if (!r.o.empty()) return r;
    const auto& polys = scenePolys(which);
    std::mt19937_64 rng(17 + 2 * uint64_t(which) + uint64_t(segments));
    std::normal_distribution<double> g;
    const size_t n = 1 << 20;
    for (size_t i = 0; i < n; ++i) {
        const int a = int(rng() % polys.size());
        int b = int(rng() % polys.size());
        while (segments && coplanar(polys[size_t(a)], polys[size_t(b)]))
            b = int(rng() % polys.size());
        const point3 o = pointOn(polys[size_t(a)], rng);
        r.o.push_back(o);
        r.from.push_back(a), r.to.push_back(b);
        r.d.push_back(segments ? pointOn(polys[size_t(b)], rng) - o
                               : glm::normalize(vec3(g(rng), g(rng), g(rng))));
    }
    return r;
}

template <class Caster> void cast(benchmark::State& state, const std::string& label) {
    const int which = int(state.range(0));
    const bool segments = state.range(1) == 1;
    const auto& polys = scenePolys(which);
    const Rays& r = rays(which, segments);
    const double t0 = now();
    const Caster caster(polys);
    const double buildMs = 1000 * (now() - t0);
    const size_t n = r.o.size();
    for (auto _ : state) {
        size_t hits = 0;
        const double start = now();
        const std::clock_t cpuStart = std::clock();
        for (size_t i = 0; i < n; ++i) {
            if (segments)
                hits += caster.occluded(r.o[i], r.d[i], 1e-9, 1 - 1e-9, r.from[i], r.to[i]);
            else
                hits += caster.intersect(r.o[i], r.d[i], 0, 1e30, r.from[i]).has_value();
        }
        const double seconds = now() - start;
        const double cpuSeconds = double(std::clock() - cpuStart) / CLOCKS_PER_SEC;
        state.counters["rays_per_s"] = double(n) / seconds;
        state.counters["rays_per_cpu_s"] = double(n) / cpuSeconds;
        state.counters["hit"] = double(hits) / double(n);
        state.counters["build_ms"] = buildMs;
    }
    state.SetLabel(label + ", " + std::to_string(polys.size()) + " polygons");
}

void bvh(benchmark::State& state) {
    cast<BvhCaster>(state, "BVH (suite's own)");
}
void rayCaster(benchmark::State& state) {
    cast<RayCaster>(state, RayCaster::kernelName());
}

} // namespace

// Both backends on one case, one after the other, before the next case.
int main(int argc, char** argv) {
    for (int scene = 0; scene < 3; ++scene)
        for (int query = 0; query < 2; ++query) {
            for (auto* b : {benchmark::RegisterBenchmark("rayCaster", rayCaster),
                            benchmark::RegisterBenchmark("bvh", bvh)})
                b->Args({scene, query})->Unit(benchmark::kMillisecond)->Iterations(3);
        }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
}
