// The display of the course's large examples (demo 11_scenes; issue: "a 100k-element solution
// keeps at least 30 frames per second at 1280x720"): the cathedral and the factory meshed into
// about 100k elements, drawn at 1280x720 from their own cameras, flat and Gouraud, with and
// without the wireframe; every element, then back faces culled, then also the level of detail
// that demo 11 uses. The camera turns a little every frame. Baselines in the same run: an empty
// clear of the frame, and the draw of every element. The values are a smooth synthetic field
// (the display's cost does not depend on them).
#include "core/display/camera_matrices.h"
#include "core/mesh/mesh.h"
#include "core/scene/large_scenes.h"
#include "gl/large_scene_renderer.h"
#include "shell/common/headless.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

using namespace rad;

namespace {

struct Fixture {
    Mesh mesh;
    std::unique_ptr<LargeSceneRenderer> renderer;
    Camera camera;
    Fixture(const Scene& scene, double elementSize) {
        mesh = meshScene(scene, {0, elementSize});
        renderer = std::make_unique<LargeSceneRenderer>(mesh);
        camera = scene.viewCamera();
        std::vector<Rgb> ev(mesh.elements.size()), vv(mesh.vertices.size());
        for (size_t i = 0; i < ev.size(); ++i) ev[i] = Rgb(1 + std::sin(mesh.elements[i].centre.x));
        for (size_t i = 0; i < vv.size(); ++i) vv[i] = Rgb(1 + std::sin(mesh.vertices[i].x));
        renderer->setElementValues(ev);
        renderer->setVertexValues(vv);
    }
};

HeadlessContext& context() {
    static const auto ctx = makeHeadlessContext(1280, 720);
    return *ctx;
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

// What the walkthrough of demo 11 turns on: surfaces seen from behind left out, blocks of
// elements at most 2 pixels a side merged (core/display/display_lod.h).
enum class Mode { every, culled, lod };
constexpr double lodPixels = 2; // as demo 11

void frames(Fixture& f, Shading shading, bool wireframe, Mode mode, benchmark::State& state) {
    LargeSceneStyle style;
    style.shading = shading;
    style.wireframe = wireframe;
    style.cullBackFaces = mode != Mode::every;
    style.lodPixels = mode == Mode::lod ? lodPixels : 0;
    // A walkthrough: the viewer turns its head a little from frame to frame (up to 6 degrees
    // either way), so every frame is a new view (the level of detail is chosen again).
    auto clip = [&](long frame) {
        Camera c = f.camera;
        const vec3 d = c.target - c.eye;
        const double a = 0.1 * std::sin(0.05 * double(frame));
        c.target = c.eye + vec3(std::cos(a) * d.x + std::sin(a) * d.z, d.y,
                                -std::sin(a) * d.x + std::cos(a) * d.z);
        return clipFromWorld(c, 1280.0 / 720, depthRangeFor(c, f.renderer->bounds()));
    };
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    f.renderer->draw(clip(0), style); // compiles the shader variants outside the timing
    glFinish();
    long frame = 0;
    for (auto _ : state) {
        // Depth and stencil cleared together, as the demo shell does (a plain fill in llvmpipe).
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        f.renderer->draw(clip(++frame), style);
        glFinish();
    }
    state.counters["elements"] = double(f.renderer->elementCount());
    state.counters["triangles"] = double(f.renderer->lastDraw().triangles);
    state.counters["fps"] =
        benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_LargeClearOnly(benchmark::State& state) {
    context();
    for (auto _ : state) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        glFinish();
    }
}

#define RAD_DISPLAY_CASES(Scene, fixture)                                                          \
    void BM_##Scene##Flat(benchmark::State& s) {                                                   \
        frames(fixture(), Shading::flat, false, Mode::every, s);                                   \
    }                                                                                              \
    void BM_##Scene##Gouraud(benchmark::State& s) {                                                \
        frames(fixture(), Shading::gouraud, false, Mode::every, s);                                \
    }                                                                                              \
    void BM_##Scene##GouraudWire(benchmark::State& s) {                                            \
        frames(fixture(), Shading::gouraud, true, Mode::every, s);                                 \
    }                                                                                              \
    void BM_##Scene##FlatCulled(benchmark::State& s) {                                             \
        frames(fixture(), Shading::flat, false, Mode::culled, s);                                  \
    }                                                                                              \
    void BM_##Scene##GouraudCulled(benchmark::State& s) {                                          \
        frames(fixture(), Shading::gouraud, false, Mode::culled, s);                               \
    }                                                                                              \
    void BM_##Scene##FlatLod(benchmark::State& s) {                                                \
        frames(fixture(), Shading::flat, false, Mode::lod, s);                                     \
    }                                                                                              \
    void BM_##Scene##GouraudLod(benchmark::State& s) {                                             \
        frames(fixture(), Shading::gouraud, false, Mode::lod, s);                                  \
    }                                                                                              \
    void BM_##Scene##GouraudWireLod(benchmark::State& s) {                                         \
        frames(fixture(), Shading::gouraud, true, Mode::lod, s);                                   \
    }
RAD_DISPLAY_CASES(Cathedral, cathedralFixture)
RAD_DISPLAY_CASES(Factory, factoryFixture)

} // namespace

BENCHMARK(BM_LargeClearOnly)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CathedralFlat)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CathedralGouraud)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CathedralGouraudWire)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CathedralFlatCulled)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CathedralGouraudCulled)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CathedralFlatLod)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CathedralGouraudLod)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CathedralGouraudWireLod)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FactoryFlat)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FactoryGouraud)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FactoryGouraudWire)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FactoryFlatCulled)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FactoryGouraudCulled)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FactoryFlatLod)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FactoryGouraudLod)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FactoryGouraudWireLod)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
