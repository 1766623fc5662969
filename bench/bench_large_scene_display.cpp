// The display of the course's large examples (demo 11_scenes; issue: "a 100k-element solution
// keeps at least 30 frames per second at 1280x720"): the cathedral and the factory meshed into
// about 100k elements, drawn at 1280x720 from their own cameras, flat and Gouraud, with and
// without the wireframe. Baseline in the same run: an empty clear of the frame. The values are a
// smooth synthetic field (the display's cost does not depend on them).
#include "core/camera_matrices.h"
#include "core/large_scenes.h"
#include "core/mesh.h"
#include "gl/scene_renderer.h"
#include "shell/offscreen/offscreen_context.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

using namespace rad;

namespace {

struct Fixture {
    Mesh mesh;
    std::unique_ptr<SceneRenderer> renderer;
    glm::dmat4 clip{1.0};
    Fixture(const Scene& scene, double elementSize) {
        mesh = meshScene(scene, {0, elementSize});
        renderer = std::make_unique<SceneRenderer>(mesh);
        Camera camera = scene.viewCamera();
        clip = clipFromWorld(camera, 1280.0 / 720, depthRangeFor(camera, renderer->bounds()));
        std::vector<Rgb> ev(mesh.elements.size()), vv(mesh.vertices.size());
        for (size_t i = 0; i < ev.size(); ++i) ev[i] = Rgb(1 + std::sin(mesh.elements[i].centre.x));
        for (size_t i = 0; i < vv.size(); ++i) vv[i] = Rgb(1 + std::sin(mesh.vertices[i].x));
        renderer->setElementValues(ev);
        renderer->setVertexValues(vv);
    }
};

OffscreenContext& context() {
    static OffscreenContext ctx{1280, 720};
    return ctx;
}

Fixture& cathedralFixture() { // cathedral:24 at 0.5 m: 103 788 elements
    context();
    static Fixture f(rad::cathedral(24), 0.5);
    return f;
}
Fixture& factoryFixture() { // factory:10 at 0.5 m: about 100k elements
    context();
    static Fixture f(rad::factory(10), 0.5);
    return f;
}

void frames(Fixture& f, Shading shading, bool wireframe, benchmark::State& state) {
    SceneStyle style;
    style.shading = shading;
    style.wireframe = wireframe;
    for (auto _ : state) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        f.renderer->draw(f.clip, style);
        glFinish();
    }
    state.counters["elements"] = double(f.renderer->elementCount());
    state.counters["fps"] =
        benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_LargeClearOnly(benchmark::State& state) {
    context();
    for (auto _ : state) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glFinish();
    }
}
void BM_CathedralFlat(benchmark::State& s) {
    frames(cathedralFixture(), Shading::flat, false, s);
}
void BM_CathedralGouraud(benchmark::State& s) {
    frames(cathedralFixture(), Shading::gouraud, false, s);
}
void BM_CathedralGouraudWire(benchmark::State& s) {
    frames(cathedralFixture(), Shading::gouraud, true, s);
}
void BM_FactoryFlat(benchmark::State& s) {
    frames(factoryFixture(), Shading::flat, false, s);
}
void BM_FactoryGouraud(benchmark::State& s) {
    frames(factoryFixture(), Shading::gouraud, false, s);
}
void BM_FactoryGouraudWire(benchmark::State& s) {
    frames(factoryFixture(), Shading::gouraud, true, s);
}

} // namespace

BENCHMARK(BM_LargeClearOnly)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CathedralFlat)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CathedralGouraud)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CathedralGouraudWire)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FactoryFlat)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FactoryGouraud)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FactoryGouraudWire)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
