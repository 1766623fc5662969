// Two-pass rendering speed (docs/BENCHMARKS.md, "Two-pass rendering"): the ray tracer of
// core/render/two_pass.h over a solved cornell-specular (a progressive hemicube solve to 1%
// unshot, done once, outside the timings) at 1280x720 and 4 stratified samples per pixel,
// depth 8, on every core. Its rate in rays per second against the bare kernel in the same run:
// the same caster (Embree, over the mesh's elements) casting the eye rays of the same image
// with nothing done at the hits, on the same threads.
// Counters: rays (cast per image), Mrays_per_s, and for the render vs_bare (its rate / the
// bare rate).
#include "core/base/parallel_for.h"
#include "core/mesh/mesh.h"
#include "core/render/two_pass.h"
#include "core/scene/builtin_scenes.h"
#include "core/solvers/progressive.h"
#include "gl/hemicube_renderer.h"
#include "shell/common/headless.h"

#include <benchmark/benchmark.h>

#include <atomic>
#include <chrono>
#include <memory>

using namespace rad;

namespace {

struct Solved {
    Scene scene = cornellSpecular();
    Mesh mesh = meshScene(scene, {100, 25});
    std::vector<Radiosity> B;
    std::unique_ptr<TwoPassRenderer> renderer;
    Solved() {
        const auto ctx = makeHeadlessContext(16, 16);
        HemicubeRow rows(mesh, {});
        ProgressiveOptions po;
        po.stopFraction = 0.01;
        ProgressiveSolver solver(mesh, rows, po);
        solver.solve();
        B = solver.radiosity();
        renderer = std::make_unique<TwoPassRenderer>(scene, mesh, B);
    }
};

Solved& solved() {
    static Solved s;
    return s;
}

double bareRate = 0; // rays per second of the bare caster, set by BM_BareEyeRays

double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

void BM_BareEyeRays(benchmark::State& state) {
    Solved& s = solved();
    const Camera cam = s.scene.viewCamera();
    const int w = 1280, h = 720, side = 2;
    double rays = 0, seconds = 0;
    for (auto _ : state) {
        const double t0 = now();
        std::atomic<long> hits{0};
        parallelFor(size_t(h), [&](size_t y) {
            long n = 0;
            for (int x = 0; x < w; ++x)
                for (int j = 0; j < side; ++j)
                    for (int i = 0; i < side; ++i) {
                        const vec3 d = TwoPassRenderer::pixelDirection(
                            cam, w, h, x + (i + 0.5) / side, double(y) + (j + 0.5) / side);
                        n += s.renderer->caster().intersect(cam.eye, d, 0, 1e30) ? 1 : 0;
                    }
            hits += n;
        });
        benchmark::DoNotOptimize(hits.load());
        seconds += now() - t0;
        rays += double(w) * h * side * side;
    }
    bareRate = rays / seconds;
    state.counters["rays"] = double(w) * h * side * side;
    state.counters["Mrays_per_s"] = bareRate / 1e6;
}

void BM_TwoPass1280x720x4(benchmark::State& state) {
    Solved& s = solved();
    TwoPassOptions o;
    o.width = 1280, o.height = 720, o.samplesPerPixel = 4, o.maxDepth = 8;
    double rays = 0, seconds = 0;
    for (auto _ : state) {
        const TwoPassImage img = s.renderer->render(s.scene.viewCamera(), o);
        benchmark::DoNotOptimize(img.radiance.rgb.data());
        rays += img.raysCast, seconds += img.seconds;
    }
    const double rate = rays / seconds;
    state.counters["rays"] = rays / double(state.iterations());
    state.counters["Mrays_per_s"] = rate / 1e6;
    if (bareRate > 0) state.counters["vs_bare"] = rate / bareRate;
    state.counters["elements"] = double(s.mesh.elements.size());
}

} // namespace

BENCHMARK(BM_BareEyeRays)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_TwoPass1280x720x4)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK_MAIN();
