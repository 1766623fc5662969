// One hemicube row (course step 6) on the Cornell box meshed to about 1k, 4k and 16k elements,
// at R = 64, 128, 256, on whatever GL the OSMesa shell gives (llvmpipe here). In the same run:
//   BM_BareDraw  the floor for this GL: the whole scene drawn into the same five viewports of
//                the same 2R x 2R R32UI + depth framebuffer, static buffers, no culling, no
//                read-back, no summing (glFinish only);
//   BM_Row       HemicubeRow::computeRow: cull per face, draw, read back once, sum;
//   BM_RowNoCull the same with every receiver drawn into all five faces (what culling buys);
//   BM_DrawOnly  the row's culled draw without read-back or summing (what those cost);
//   BM_BareDrawShared     the bare draw with vertices shared between elements (indexed mesh
//                         vertices, as the scene renderer draws them; the ids would be wrong)
//   BM_BareDrawReadOnce   the bare draw plus one read-back of the 2R x 2R cross
//   BM_BareDrawReadFive   the bare draw plus five read-backs, one per face.
// Rows cycle over the mesh's patch centres. Arguments: element size (tenths of a mm), R. Times
// and rows/s are wall-clock; the CPU column is the whole process's (llvmpipe rasterises on its
// own threads), a steadier measure of the work on a loaded machine.
#include "core/formfactors/formfactor_analytic.h"
#include "core/mesh/mesh.h"
#include "core/scene/builtin_scenes.h"
#include "gl/default_framebuffer.h"
#include "gl/hemicube_renderer.h"
#include "gl/shader.h"
#include "shell/common/headless.h"

#include <benchmark/benchmark.h>

#include <map>
#include <memory>

using namespace rad;

namespace {

HeadlessContext& context() {
    static const auto ctx = makeHeadlessContext(16, 16);
    return *ctx;
}

const Mesh& cornellMesh(double elementSize) {
    static std::map<double, Mesh> meshes;
    auto it = meshes.find(elementSize);
    if (it == meshes.end())
        it = meshes.emplace(elementSize, meshScene(cornellBox(), {4 * elementSize, elementSize}))
                 .first;
    return it->second;
}

// The bare draw: the same vertices (one per polygon corner, with its id), one static index
// buffer of every triangle, five viewports, a pass-through shader writing the id.
struct BareDraw {
    GLuint program = 0, vao = 0, vbo = 0, ibo = 0, fbo = 0, colour = 0, depth = 0;
    GLsizei indexCount = 0;
    Hemicube cube;
    double nearD = 1, farD = 2;

    BareDraw(const Mesh& mesh, int R, bool shared = false) {
        cube.resolution = R;
        cube.init();
        struct V {
            float x, y, z;
            uint32_t id;
        };
        std::vector<V> vs;
        std::vector<uint32_t> idx;
        Bounds b;
        auto polys = elementPolygons(mesh);
        if (shared) {
            for (auto& v : mesh.vertices) {
                vs.push_back({float(v.x), float(v.y), float(v.z), 1u});
                b.add(v);
            }
            for (auto& e : mesh.elements)
                for (int c = 1; c + 1 < e.cornerCount; ++c)
                    idx.insert(idx.end(), {uint32_t(e.corners[0]), uint32_t(e.corners[size_t(c)]),
                                           uint32_t(e.corners[size_t(c + 1)])});
            polys.clear();
        }
        for (size_t k = 0; k < polys.size(); ++k) {
            uint32_t first = uint32_t(vs.size());
            for (auto& p : polys[k].vertices) {
                vs.push_back({float(p.x), float(p.y), float(p.z), uint32_t(k + 1)});
                b.add(p);
            }
            for (uint32_t v = 1; v + 1 < polys[k].vertices.size(); ++v)
                idx.insert(idx.end(), {first, first + v, first + v + 1});
        }
        nearD = 1e-3 * b.diagonal();
        farD = 2 * b.diagonal();
        indexCount = GLsizei(idx.size());
        program = compileProgram(R"(
layout(location = 0) in vec3 position;
layout(location = 1) in uint id;
uniform mat4 clipFromWorld;
flat out uint itemId;
void main() { itemId = id; gl_Position = clipFromWorld * vec4(position, 1.0); })",
                                 R"(
flat in uint itemId;
layout(location = 0) out uint item;
void main() { item = gl_FrontFacing ? itemId : 0u; })",
                                 "bare draw");
        glGenVertexArrays(1, &vao);
        glBindVertexArray(vao);
        glGenBuffers(1, &vbo);
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vs.size() * sizeof(V)), vs.data(), GL_STATIC_DRAW);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(V), nullptr);
        glEnableVertexAttribArray(1);
        glVertexAttribIPointer(1, 1, GL_UNSIGNED_INT, sizeof(V),
                               reinterpret_cast<void*>(3 * sizeof(float)));
        glGenBuffers(1, &ibo);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(idx.size() * 4), idx.data(),
                     GL_STATIC_DRAW);
        glBindVertexArray(0);
        const int n = 2 * R;
        glGenTextures(1, &colour);
        glBindTexture(GL_TEXTURE_2D, colour);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_R32UI, n, n, 0, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
        glGenRenderbuffers(1, &depth);
        glBindRenderbuffer(GL_RENDERBUFFER, depth);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, n, n);
        glGenFramebuffers(1, &fbo);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour, 0);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
        bindDefaultFramebuffer();
    }
    ~BareDraw() {
        glDeleteProgram(program);
        glDeleteFramebuffers(1, &fbo);
        glDeleteRenderbuffers(1, &depth);
        glDeleteTextures(1, &colour);
        glDeleteBuffers(1, &ibo);
        glDeleteBuffers(1, &vbo);
        glDeleteVertexArrays(1, &vao);
    }
    std::vector<uint32_t> items;
    void draw(const point3& p, const vec3& n, int readBacks = 0) {
        TangentFrame frame = tangentFrame(p, n);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glEnable(GL_DEPTH_TEST);
        glDisable(GL_CULL_FACE);
        const GLuint zero[4] = {0, 0, 0, 0};
        const GLfloat one = 1;
        glViewport(0, 0, 2 * cube.resolution, 2 * cube.resolution);
        glClearBufferuiv(GL_COLOR, 0, zero);
        glClearBufferfv(GL_DEPTH, 0, &one);
        glUseProgram(program);
        glBindVertexArray(vao);
        GLint loc = glGetUniformLocation(program, "clipFromWorld");
        for (auto& F : cube.faces) {
            glViewport(F.x0, F.y0, F.width, F.height);
            glm::mat4 clip(clipFromEye(F, nearD, farD) * eyeFromHemicube(F) *
                           hemicubeFromWorld(frame));
            glUniformMatrix4fv(loc, 1, GL_FALSE, &clip[0][0]);
            glDrawElements(GL_TRIANGLES, indexCount, GL_UNSIGNED_INT, nullptr);
        }
        const int side = 2 * cube.resolution;
        items.resize(size_t(side) * size_t(side));
        if (readBacks == 1) {
            glReadPixels(0, 0, side, side, GL_RED_INTEGER, GL_UNSIGNED_INT, items.data());
        } else if (readBacks == 5) {
            size_t offset = 0;
            for (auto& F : cube.faces) {
                glReadPixels(F.x0, F.y0, F.width, F.height, GL_RED_INTEGER, GL_UNSIGNED_INT,
                             items.data() + offset);
                offset += size_t(F.width) * size_t(F.height);
            }
        } else {
            glFinish();
        }
        glBindVertexArray(0);
        bindDefaultFramebuffer();
    }
};

void counters(benchmark::State& state, const Mesh& mesh) {
    state.counters["elements"] = double(mesh.elements.size());
    state.counters["rows/s"] =
        benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void bareBenchmark(benchmark::State& state, bool shared, int readBacks) {
    context();
    const Mesh& mesh = cornellMesh(double(state.range(0)) / 10);
    BareDraw bare(mesh, int(state.range(1)), shared);
    size_t k = 0;
    for (auto _ : state) {
        const Patch& p = mesh.patches[k++ % mesh.patches.size()];
        bare.draw(p.polygon.centroid, p.polygon.normal, readBacks);
    }
    counters(state, mesh);
}

void BM_BareDraw(benchmark::State& state) {
    bareBenchmark(state, false, 0);
}
void BM_BareDrawShared(benchmark::State& state) {
    bareBenchmark(state, true, 0);
}
void BM_BareDrawReadOnce(benchmark::State& state) {
    bareBenchmark(state, false, 1);
}
void BM_BareDrawReadFive(benchmark::State& state) {
    bareBenchmark(state, false, 5);
}

void rowBenchmark(benchmark::State& state, bool cull, bool readBack) {
    context();
    const Mesh& mesh = cornellMesh(double(state.range(0)) / 10);
    HemicubeSettings s;
    s.resolution = int(state.range(1));
    s.cullFaces = cull;
    HemicubeRenderer renderer(mesh, s);
    HemicubeRow row(renderer);
    std::vector<double> f;
    size_t k = 0, triangles = 0;
    for (auto _ : state) {
        const Patch& p = mesh.patches[k++ % mesh.patches.size()];
        if (readBack) {
            row.computeRow({p.polygon, 1, p.elements, {}}, f);
        } else {
            HemicubeDraw d;
            d.skip = p.elements;
            d.readBack = false;
            renderer.render(p.polygon.centroid, p.polygon.normal, d);
        }
        triangles += renderer.lastTriangleCount();
    }
    counters(state, mesh);
    state.counters["triangles/row"] = double(triangles) / double(std::max<size_t>(1, k));
}

void BM_Row(benchmark::State& state) {
    rowBenchmark(state, true, true);
}
void BM_RowNoCull(benchmark::State& state) {
    rowBenchmark(state, false, true);
}
void BM_DrawOnly(benchmark::State& state) {
    rowBenchmark(state, true, false);
}

// Element sizes in tenths of a mm: 55 mm ~ 1.1k elements, 27 mm ~ 4.2k, 13.5 mm ~ 16.2k.
void arguments(benchmark::internal::Benchmark* b) {
    for (int e : {550, 270, 135})
        for (int R : {64, 128, 256}) b->Args({e, R});
    b->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
}

} // namespace

BENCHMARK(BM_BareDraw)->Apply(arguments);
BENCHMARK(BM_Row)->Apply(arguments);
BENCHMARK(BM_RowNoCull)->Apply(arguments);
BENCHMARK(BM_DrawOnly)->Apply(arguments);
BENCHMARK(BM_BareDrawShared)->Apply(arguments);
BENCHMARK(BM_BareDrawReadOnce)->Apply(arguments);
BENCHMARK(BM_BareDrawReadFive)->Apply(arguments);

BENCHMARK_MAIN();
