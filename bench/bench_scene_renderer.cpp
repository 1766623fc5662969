// The display's speed (course step 8: "once solved, moving the viewer costs one Z-buffer pass"):
// a Cornell box meshed into about 100k elements drawn at 1280x720, flat and Gouraud, plus the
// cost of new values (buffer sub-data). Baseline in the same run: an empty clear of the frame.
#include "core/display/camera_matrices.h"
#include "core/mesh/mesh.h"
#include "core/scene/builtin_scenes.h"
#include "gl/scene_renderer.h"
#include "shell/common/headless.h"

#include <benchmark/benchmark.h>

#include <memory>

using namespace rad;

namespace {

struct Fixture {
    std::unique_ptr<HeadlessContext> ctx = makeHeadlessContext(1280, 720);
    Mesh mesh = meshScene(cornellBox(), {0, 5.4}); // 5.4 mm elements: about 100k of them
    SceneRenderer renderer{mesh};
    Camera camera = cornellBox().viewCamera();
    glm::dmat4 clip = clipFromWorld(camera, 1280.0 / 720, depthRangeFor(camera, renderer.bounds()));
    Fixture() {
        std::vector<Rgb> ev(mesh.elements.size()), vv(mesh.vertices.size());
        for (size_t i = 0; i < ev.size(); ++i) ev[i] = Rgb(double(i % 97) / 97);
        for (size_t i = 0; i < vv.size(); ++i) vv[i] = Rgb(double(i % 89) / 89);
        renderer.setElementValues(ev);
        renderer.setVertexValues(vv);
    }
};

Fixture& fixture() {
    static auto f = std::make_unique<Fixture>();
    return *f;
}

void frame(Shading shading, benchmark::State& state) {
    Fixture& f = fixture();
    SceneStyle style;
    style.shading = shading;
    for (auto _ : state) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        f.renderer.draw(f.clip, style);
        glFinish();
    }
    state.counters["elements"] = double(f.renderer.elementCount());
    state.counters["fps"] =
        benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_ClearOnly(benchmark::State& state) {
    fixture();
    for (auto _ : state) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glFinish();
    }
}
void BM_DrawFlat(benchmark::State& state) {
    frame(Shading::flat, state);
}
void BM_DrawGouraud(benchmark::State& state) {
    frame(Shading::gouraud, state);
}
void BM_UpdateValues(benchmark::State& state) {
    Fixture& f = fixture();
    std::vector<Rgb> ev(f.mesh.elements.size(), Rgb(0.5)), vv(f.mesh.vertices.size(), Rgb(0.5));
    for (auto _ : state) {
        f.renderer.setElementValues(ev);
        f.renderer.setVertexValues(vv);
        glFinish();
    }
}

} // namespace

BENCHMARK(BM_ClearOnly)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DrawFlat)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DrawGouraud)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_UpdateValues)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
