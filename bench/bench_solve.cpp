// Solver speed and memory on the Cornell box (docs/BENCHMARKS.md, "Solvers"): progressive
// refinement to 1% unshot at about 1k, 4k and 16k elements, and the full matrix with
// Gauss-Seidel at 1k and 4k (matrix build and solve reported apart). Form factors by the
// item-buffer hemicube, R = 128, in an OSMesa context. Each case runs once (they take seconds);
// the counters carry the figures:
//   elements, patches, shots or sweeps, build_s (the matrix), solve_s, total_s,
//   peak_MiB (the process's peak resident memory so far, OSMesa context included: run one case
//   per process, --benchmark_filter, to read each case's own peak),
//   data_MiB (the solver's own arrays: B, dB and a row for progressive; F for the matrix).
// Baseline in the same run: the progressive case at 1k elements, patches of 4 elements' edge;
// "vs_1k" = total_s / its total_s.
#include "core/scene/builtin_scenes.h"
#include "core/solvers/gauss_seidel.h"
#include "core/solvers/progressive.h"
#include "core/solvers/radiosity_system.h"
#include "gl/hemicube_renderer.h"
#include "shell/common/headless.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <fstream>
#include <memory>
#include <string>

using namespace rad;

namespace {

double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

// Resident memory of this process, MiB: now (VmRSS) or at its peak so far (VmHWM).
double residentMiB(const char* which = "VmRSS:") {
    std::ifstream in("/proc/self/status");
    std::string key;
    while (in >> key) {
        if (key == which) {
            double kb = 0;
            in >> kb;
            return kb / 1024;
        }
        std::getline(in, key);
    }
    return 0;
}

HeadlessContext& context() {
    static const auto c = makeHeadlessContext(64, 64);
    return *c;
}

// Element sizes (mm) that give about 1k, 4k and 16k elements.
double elementSizeFor(int thousands) {
    return thousands == 1 ? 55 : thousands == 4 ? 27 : 13.5;
}

double baselineSeconds = 0;

// Arguments: thousands of elements, patch edge in element edges (4: about 16 elements per
// patch shoot together; 2: about 4, more shots).
void progressive(benchmark::State& state) {
    context();
    const int k = int(state.range(0));
    const double e = elementSizeFor(k), patchFactor = double(state.range(1));
    for (auto _ : state) {
        const double t0 = now();
        Mesh mesh = meshScene(cornellBox(), {patchFactor * e, e});
        HemicubeRow rows(mesh);
        ProgressiveOptions o;
        o.stopFraction = 0.01;
        ProgressiveSolver solver(mesh, rows, o);
        const double t1 = now();
        solver.solve();
        const double t2 = now();
        state.counters["elements"] = double(mesh.elements.size());
        state.counters["patches"] = double(mesh.patches.size());
        state.counters["shots"] = solver.shots();
        state.counters["unshot"] = solver.unshotFraction();
        state.counters["build_s"] = t1 - t0; // mesh and hemicube upload
        state.counters["solve_s"] = t2 - t1;
        state.counters["total_s"] = t2 - t0;
        state.counters["peak_MiB"] = residentMiB("VmHWM:");
        state.counters["data_MiB"] =
            double(mesh.elements.size()) * (2 * sizeof(Radiosity) + sizeof(double)) / (1 << 20);
        if (k == 1 && patchFactor == 4) baselineSeconds = t2 - t0;
        if (baselineSeconds > 0) state.counters["vs_1k"] = (t2 - t0) / baselineSeconds;
    }
}

void fullMatrixGaussSeidel(benchmark::State& state) {
    context();
    const int k = int(state.range(0));
    const double e = elementSizeFor(k);
    for (auto _ : state) {
        const double t0 = now();
        Mesh mesh = meshScene(cornellBox(), {0, e}); // patches play no part in the full matrix
        HemicubeRow rows(mesh);
        RadiositySystem system(mesh, rows);
        const double t1 = now();
        GaussSeidel gs(system, {1e-4, 1000});
        gs.solve();
        const double t2 = now();
        state.counters["elements"] = double(mesh.elements.size());
        state.counters["sweeps"] = gs.iterations();
        state.counters["residual"] = gs.residual();
        state.counters["build_s"] = t1 - t0; // mesh, upload and one hemicube row per element
        state.counters["solve_s"] = t2 - t1;
        state.counters["total_s"] = t2 - t0;
        state.counters["peak_MiB"] = residentMiB("VmHWM:");
        state.counters["data_MiB"] = double(matrixBytes(mesh.elements.size())) / (1 << 20);
        if (baselineSeconds > 0) state.counters["vs_1k"] = (t2 - t0) / baselineSeconds;
    }
}

} // namespace

BENCHMARK(progressive)
    ->Args({1, 4})
    ->Args({4, 4})
    ->Args({16, 4})
    ->Args({1, 2})
    ->Args({4, 2})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK(fullMatrixGaussSeidel)->Arg(1)->Arg(4)->Iterations(1)->Unit(benchmark::kSecond);

BENCHMARK_MAIN();
