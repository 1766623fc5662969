// Two-pass rendering speed (docs/BENCHMARKS.md, "Two-pass rendering"): the ray tracer of
// core/render/two_pass.h over a solved cornell-specular (a progressive hemicube solve to 1%
// unshot, done once, outside the timings) at 1280x720 and 4 stratified samples per pixel,
// depth 8, on every core. Its rate in rays per second against the bare kernel in the same run,
// on the same threads: the same caster (Embree, over the mesh's elements; RayCaster::intersect
// is rtcIntersect1 and, for a ray that leaves a polygon, the filter that skips it) casting
//  - BM_BareEyeRays: the eye rays of the same image, nothing done at the hits;
//  - BM_BareSameRays: every ray the two-pass image casts (eye, reflected, refracted: each
//    pixel sample's ray tree, collected once outside the timing), in the same order, with the
//    same polygon skipped, nothing done at the hits.
// Counters: rays (cast per image), Mrays_per_s, and for the render vs_bare (its rate / the
// bare rate of the same rays).
#include "core/base/parallel_for.h"
#include "core/base/random.h"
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

double bareRate = 0; // rays per second of the bare caster on the same rays (BM_BareSameRays)

constexpr int imageWidth = 1280, imageHeight = 720, samplesPerPixel = 4;

TwoPassOptions imageOptions() {
    TwoPassOptions o;
    o.width = imageWidth, o.height = imageHeight, o.samplesPerPixel = samplesPerPixel;
    o.maxDepth = 8;
    o.surfaceIds = false; // the rays of the image only
    return o;
}

// One ray as the renderer casts it: origin, direction, the polygon it leaves (-1: none).
struct Ray {
    float o[3], d[3];
    int ignore;
};

// Every ray of the two-pass image, row by row: each pixel's samples drawn as renderPixelRows
// draws them (core/render/render_rows.h), each sample's ray tree (TwoPassRenderer::rayTree) in
// the order the renderer traces it; a segment's ray leaves the element its parent met.
const std::vector<std::vector<Ray>>& imageRays() {
    static const std::vector<std::vector<Ray>> rows = [] {
        Solved& s = solved();
        const TwoPassOptions o = imageOptions();
        const Camera cam = s.scene.viewCamera();
        const int side = strataSide(o.samplesPerPixel);
        std::vector<std::vector<Ray>> out(size_t(o.height));
        parallelFor(size_t(o.height), [&](size_t y) {
            for (int x = 0; x < o.width; ++x) {
                std::uint64_t st =
                    streamSeed(o.seed, y * std::uint64_t(o.width) + std::uint64_t(x));
                for (int j = 0; j < side; ++j)
                    for (int i = 0; i < side; ++i) {
                        const double px = x + stratified(i, side, uniform01(st));
                        const double py = double(y) + stratified(j, side, uniform01(st));
                        const vec3 d =
                            TwoPassRenderer::pixelDirection(cam, o.width, o.height, px, py);
                        const std::vector<RaySegment> tree = s.renderer->rayTree(cam.eye, d, o);
                        std::vector<int> metAt(tree.size() + 1, -1); // per depth: element met
                        for (const RaySegment& seg : tree) {
                            const vec3 dir = glm::normalize(seg.to - seg.from);
                            Ray r{{float(seg.from.x), float(seg.from.y), float(seg.from.z)},
                                  {float(dir.x), float(dir.y), float(dir.z)},
                                  seg.depth > 0 ? metAt[size_t(seg.depth - 1)] : -1};
                            metAt[size_t(seg.depth)] = seg.element;
                            out[y].push_back(r);
                        }
                    }
            }
        });
        return out;
    }();
    return rows;
}

double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

void BM_BareEyeRays(benchmark::State& state) {
    Solved& s = solved();
    const Camera cam = s.scene.viewCamera();
    const int w = imageWidth, h = imageHeight, side = 2;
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
    state.counters["rays"] = double(w) * h * side * side;
    state.counters["Mrays_per_s"] = rays / seconds / 1e6;
}

void BM_BareSameRays(benchmark::State& state) {
    const std::vector<std::vector<Ray>>& rows = imageRays();
    const RayCaster& caster = solved().renderer->caster();
    double count = 0;
    for (const auto& r : rows) count += double(r.size());
    double rays = 0, seconds = 0;
    for (auto _ : state) {
        const double t0 = now();
        std::atomic<long> hits{0};
        parallelFor(rows.size(), [&](size_t y) {
            long n = 0;
            for (const Ray& r : rows[y])
                n += caster.intersect(point3(r.o[0], r.o[1], r.o[2]), vec3(r.d[0], r.d[1], r.d[2]),
                                      0, 1e30, r.ignore)
                         ? 1
                         : 0;
            hits += n;
        });
        benchmark::DoNotOptimize(hits.load());
        seconds += now() - t0;
        rays += count;
    }
    bareRate = rays / seconds;
    state.counters["rays"] = count;
    state.counters["Mrays_per_s"] = bareRate / 1e6;
}

void BM_TwoPass1280x720x4(benchmark::State& state) {
    Solved& s = solved();
    const TwoPassOptions o = imageOptions();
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
BENCHMARK(BM_BareSameRays)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_TwoPass1280x720x4)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK_MAIN();
