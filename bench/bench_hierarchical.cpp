// Hierarchical radiosity against progressive refinement on the Cornell box (docs/BENCHMARKS.md,
// "Hierarchical radiosity"), and the ray caster's speed. Each solve runs once; counters:
//   hierarchical: links, leaves, links_per_leaf, sweeps, solve_s (links + sweeps), max_err
//     (the largest relative error of a surface's mean against the path tracer of
//     tests/support/path_tracer.h, 40 000 paths a surface, computed once), vs_progressive;
//   progressive: the baseline in the same run (about 4k elements, patches of 4 x 4 elements,
//     hemicube R = 128, to 1% unshot), its max_err likewise;
//   rays: occluded() queries per second, random segments between points of the box's
//     polygons, one thread and all threads (parallelFor);
//   formFactorOracle: links and leaves at a fixed form-factor epsilon, four smallest areas;
//   large: a large scene with clustering at three epsilons (the leaves grow about 4 times a
//     step): links, leaves, links_per_leaf (about constant if the links grow linearly).
#include "core/base/parallel_for.h"
#include "core/geometry/ray_caster.h"
#include "core/mesh/surface_means.h"
#include "core/scene/builtin_scenes.h"
#include "core/solvers/hierarchical.h"
#include "core/solvers/progressive.h"
#include "gl/hemicube_renderer.h"
#include "shell/common/headless.h"
#include "support/path_tracer.h"

#include <benchmark/benchmark.h>

#include <atomic>
#include <chrono>
#include <random>

using namespace rad;

namespace {

double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

const std::vector<Rgb>& reference() {
    static const std::vector<Rgb> means = [] {
        const Scene scene = cornellBox();
        const radtest::PathTracer tracer(scene);
        std::vector<Rgb> out;
        for (size_t s = 0; s < scene.surfaces.size(); ++s) {
            Rgb mean, err;
            tracer.surfaceMean(int(s), 40000, 1234 + s, mean, err);
            out.push_back(mean);
        }
        return out;
    }();
    return means;
}

double maxError(const std::vector<Rgb>& means) {
    double worst = 0;
    for (size_t s = 0; s < means.size(); ++s)
        for (int c = 0; c < 3; ++c)
            if (reference()[s][c] > 0)
                worst =
                    std::max(worst, std::fabs(means[s][c] - reference()[s][c]) / reference()[s][c]);
    return worst;
}

// Each surface's area mean with the floor under the blocks black, as the tracer sees it: a
// leaf's B is the radiosity of its open part (HierarchicalNode::exposed)
std::vector<Rgb> openMeans(const HierarchicalSolver& solver, size_t surfaces) {
    std::vector<Rgb> means(surfaces, Rgb(0.0));
    std::vector<double> areas(surfaces, 0.0);
    for (int i : solver.leafNodes()) {
        const HierarchicalNode& n = solver.nodes()[size_t(i)];
        means[size_t(n.surface)] += n.B * n.exposed * n.poly.area;
        areas[size_t(n.surface)] += n.poly.area;
    }
    for (size_t s = 0; s < surfaces; ++s) means[s] /= std::max(areas[s], 1e-300);
    return means;
}

double baselineSeconds = 0;

void progressive(benchmark::State& state) {
    static const auto context = makeHeadlessContext(64, 64);
    for (auto _ : state) {
        const double t0 = now();
        Mesh mesh = meshScene(cornellBox(), {108, 27});
        HemicubeRow rows(mesh);
        ProgressiveOptions o;
        o.stopFraction = 0.01;
        ProgressiveSolver solver(mesh, rows, o);
        solver.solve();
        baselineSeconds = now() - t0;
        state.counters["elements"] = double(mesh.elements.size());
        state.counters["solve_s"] = baselineSeconds;
        state.counters["max_err"] = maxError(surfaceMeans(mesh, solver.radiosity()));
    }
}

// Arguments: epsilon and the minimum area, both in millionths
void hierarchical(benchmark::State& state) {
    const Scene scene = cornellBox();
    HierarchicalOptions o;
    o.epsilon = double(state.range(0)) * 1e-6;
    o.minArea = double(state.range(1)) * 1e-6;
    o.clustering = state.range(2) != 0;
    for (auto _ : state) {
        const double t0 = now();
        HierarchicalSolver solver(scene, o);
        solver.solve();
        const double seconds = now() - t0;
        const auto& st = solver.stats();
        state.counters["links"] = double(st.links);
        state.counters["leaves"] = double(st.leaves);
        state.counters["links_per_leaf"] = double(st.links) / double(st.leaves);
        state.counters["sweeps"] = st.iterations;
        state.counters["solve_s"] = seconds;
        state.counters["max_err"] = maxError(openMeans(solver, scene.surfaces.size()));
        if (baselineSeconds > 0) state.counters["vs_progressive"] = seconds / baselineSeconds;
    }
}

// Argument: 1 for one thread, 0 for parallelFor over every core
void rays(benchmark::State& state) {
    const Scene scene = cornellBox();
    const ScenePolygons flat = scenePolygons(scene);
    const RayCaster caster(flat.polygons);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    const size_t n = 1 << 20;
    std::vector<point3> a(n), b(n);
    std::vector<int> pa(n), pb(n);
    for (size_t i = 0; i < n; ++i) {
        pa[i] = int(rng() % flat.polygons.size()), pb[i] = int(rng() % flat.polygons.size());
        const auto& P = flat.polygons[size_t(pa[i])].vertices;
        const auto& Q = flat.polygons[size_t(pb[i])].vertices;
        a[i] = P[0] + u(rng) * (P[1] - P[0]) + u(rng) * (P[P.size() - 1] - P[0]) * 0.5;
        b[i] = Q[0] + u(rng) * (Q[1] - Q[0]) + u(rng) * (Q[Q.size() - 1] - Q[0]) * 0.5;
    }
    const bool serial = state.range(0) == 1;
    for (auto _ : state) {
        std::atomic<size_t> blocked{0};
        const double t0 = now();
        auto one = [&](size_t i) {
            if (caster.occluded(a[i], b[i] - a[i], 1e-5, 1 - 1e-5, pa[i], pb[i])) ++blocked;
        };
        if (serial)
            for (size_t i = 0; i < n; ++i) one(i);
        else
            parallelFor(n, one, 1024);
        const double seconds = now() - t0;
        state.counters["rays_per_s"] = double(n) / seconds;
        state.counters["blocked"] = double(blocked) / double(n);
        state.counters["threads"] = serial ? 1 : workerThreads();
    }
    state.SetLabel(RayCaster::kernelName());
}

// One solve per iteration: its time, links, leaves and links per leaf as counters.
void solveAndCount(benchmark::State& state, const Scene& scene, const HierarchicalOptions& o) {
    for (auto _ : state) {
        const double t0 = now();
        HierarchicalSolver solver(scene, o);
        solver.solve();
        const auto& st = solver.stats();
        state.counters["solve_s"] = now() - t0;
        state.counters["links"] = double(st.links);
        state.counters["leaves"] = double(st.leaves);
        state.counters["links_per_leaf"] = double(st.links) / double(st.leaves);
    }
}

// Arguments: epsilon in millionths; cathedral:6 with clustering, the default minimum area
// divided by 16 so that epsilon alone sets the leaves
void large(benchmark::State& state) {
    const Scene scene = loadSceneArgument("cathedral:6");
    HierarchicalOptions o;
    o.epsilon = double(state.range(0)) * 1e-6;
    o.minArea = 2e-5 / 16;
    o.clustering = true;
    o.tolerance = 1e-3;
    solveAndCount(state, scene, o);
}

// Hanrahan et al.'s experiment: the form-factor oracle at a fixed epsilon (0.05) on the Cornell
// box, the smallest area (argument, in millionths of the scene's area) falling 4 times a step;
// the leaves follow the smallest area and links_per_leaf stays about constant (linear growth).
// The power oracle's links per leaf, by contrast, grow as its epsilon falls (the `hierarchical`
// rows above).
void formFactorOracle(benchmark::State& state) {
    const Scene scene = cornellBox();
    HierarchicalOptions o;
    o.oracle = HierarchicalOracle::formFactor;
    o.epsilon = 0.05;
    o.minArea = double(state.range(0)) * 1e-6;
    solveAndCount(state, scene, o);
}

} // namespace

BENCHMARK(progressive)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(hierarchical)
    ->Args({200, 20, 0})
    ->Args({100, 10, 0})
    ->Args({50, 5, 0})
    ->Args({20, 2, 0})
    ->Args({200, 20, 1})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK(rays)->Arg(1)->Arg(0)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(formFactorOracle)
    ->Arg(1600)
    ->Arg(400)
    ->Arg(100)
    ->Arg(25)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK(large)->Arg(40)->Arg(10)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_MAIN();
