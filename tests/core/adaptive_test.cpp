// Adaptive subdivision (course step 10): it refines where the radiosity changes fast (the
// shadow boundaries at the Cornell blocks' feet) and not where it is smooth (mid-floor), keeps
// areas, and leaves T-vertices that the display interpolates so Gouraud shading has no crack.
#include "test_rows.h"

#include "core/mesh/adaptive.h"
#include "core/mesh/display_mesh.h"
#include "core/mesh/vertex_radiosity.h"
#include "core/scene/builtin_scenes.h"
#include "core/solvers/pipeline.h"

#include <gtest/gtest.h>

#include <map>

using namespace rad;
using namespace radtest;

namespace {

int surfaceIndex(const Scene& s, const std::string& name) {
    for (size_t i = 0; i < s.surfaces.size(); ++i)
        if (s.surfaces[i].name == name) return int(i);
    return -1;
}

// Distance in the floor plane (x, z) from a point to the outline of a block's footprint.
double distanceToOutline(double x, double z, const std::vector<vec2>& outline) {
    double best = 1e300;
    for (size_t k = 0; k < outline.size(); ++k) {
        vec2 a = outline[k], b = outline[(k + 1) % outline.size()], p{x, z};
        double t = std::clamp(glm::dot(p - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0);
        best = std::min(best, glm::length(p - (a + t * (b - a))));
    }
    return best;
}

// The Cornell box, solved progressively with occlusion (rows: Lambert's formula, each receiver's
// centre tested by a ray), then subdivided `passes` times, the solution continued each time
// (core/solvers/pipeline.h).
struct AdaptiveCornell {
    Scene scene = cornellBox();
    Mesh mesh;
    std::vector<Radiosity> B;
    size_t uniformElements = 0;
    AdaptiveCornell(int passes) {
        PipelineOptions o;
        o.mesh = {140, 70};
        o.progressive.stopFraction = 0.01;
        AdaptiveOptions ao;
        ao.threshold = 0.3;
        ao.minSize = 8;
        o.adaptive = ao;
        o.adaptivePasses = passes;
        SolvePipeline pipeline(scene, o, [this](const Mesh& m) {
            return std::make_unique<ExactRow>(m, allPolygons(scene));
        });
        pipeline.run();
        mesh = pipeline.mesh();
        B = pipeline.solver().radiosity();
        uniformElements = pipeline.stats().uniformElements;
    }
};

// Solved once, shared by the tests below (a few seconds).
const AdaptiveCornell& adaptiveCornell() {
    static const AdaptiveCornell c(3);
    return c;
}

} // namespace

TEST(Adaptive, RefinesTheBlocksContactLinesMoreThanMidFloor) {
    const AdaptiveCornell& c = adaptiveCornell();
    ASSERT_GT(c.mesh.elements.size(), c.uniformElements);
    const int floor = surfaceIndex(c.scene, "floor");
    const std::vector<vec2> shortBlock{{130, 65}, {82, 225}, {240, 272}, {290, 114}};
    const std::vector<vec2> tallBlock{{423, 247}, {265, 296}, {314, 456}, {472, 406}};
    // Element density (elements per m² of floor) in a 40 mm band along the blocks' feet, and
    // more than 150 mm from both blocks (the middle of the open floor).
    double nearArea = 0, farArea = 0;
    int nearCount = 0, farCount = 0;
    for (auto& e : c.mesh.elements) {
        if (e.surface != floor) continue;
        double d = std::min(distanceToOutline(e.centre.x, e.centre.z, shortBlock),
                            distanceToOutline(e.centre.x, e.centre.z, tallBlock));
        if (d < 40)
            nearArea += e.area, ++nearCount;
        else if (d > 150)
            farArea += e.area, ++farCount;
    }
    ASSERT_GT(nearCount, 0);
    ASSERT_GT(farCount, 0);
    const double nearDensity = nearCount / nearArea, farDensity = farCount / farArea;
    // Three passes can make the band up to 64 times denser; ask for at least 4 times.
    EXPECT_GT(nearDensity, 4 * farDensity) << nearCount << " near, " << farCount << " far";
}

TEST(Adaptive, KeepsAreasPatchesAndFindsEveryTVertex) {
    const AdaptiveCornell& c = adaptiveCornell();
    const Mesh& m = c.mesh;
    EXPECT_NEAR(m.totalArea(), c.scene.totalArea(), 1e-6 * c.scene.totalArea());
    for (auto& p : m.patches) {
        double sum = 0;
        for (int e : p.elements) sum += m.elements[size_t(e)].area;
        EXPECT_NEAR(sum, p.polygon.area, 1e-6 * p.polygon.area);
    }
    // Brute force: every vertex lying strictly inside an edge of an element of its own flat
    // piece must be listed as hanging on that element.
    std::map<int, int> planeOf;
    for (auto& e : m.elements)
        for (int k = 0; k < e.cornerCount; ++k) planeOf[e.corners[size_t(k)]] = e.plane;
    std::map<int, const HangingVertex*> listed;
    for (auto& h : m.hanging) listed[h.vertex] = &h;
    int found = 0;
    for (size_t i = 0; i < m.elements.size(); ++i) {
        const Element& e = m.elements[i];
        for (int k = 0; k < e.cornerCount; ++k) {
            const point3 a = m.vertices[size_t(e.corners[size_t(k)])];
            const point3 b = m.vertices[size_t(e.corners[size_t((k + 1) % e.cornerCount)])];
            for (auto& [v, plane] : planeOf) {
                if (plane != e.plane) continue;
                const point3 p = m.vertices[size_t(v)];
                const double t = glm::dot(p - a, b - a) / glm::dot(b - a, b - a);
                if (t <= 1e-6 || t >= 1 - 1e-6) continue;
                if (glm::length(p - (a + t * (b - a))) > 1e-6) continue;
                ++found;
                ASSERT_TRUE(listed.count(v)) << "vertex " << v << " hangs on element " << i;
                EXPECT_EQ(listed[v]->host, int(i));
            }
        }
    }
    EXPECT_GT(found, 0); // the passes did leave T-vertices
    EXPECT_EQ(size_t(found), m.hanging.size());
}

TEST(VertexRadiosity, GouraudOfAUniformlyLitSurfaceHasNoSeams) {
    // A white furnace: every element has B = 2. Refine a few elements (by a made-up field) so
    // there are T-vertices; every vertex must still read 2: no seam at the pieces' edges, none at
    // the T-vertices.
    Mesh mesh = meshScene(furnaceCube(), {0.5, 0.25});
    std::vector<Radiosity> field(mesh.elements.size());
    for (size_t i = 0; i < field.size(); ++i)
        field[i] = Rgb(mesh.elements[i].centre.x < 0.3 ? 1.0 : 3.0);
    Refinement r = subdivide(mesh, field, {0.1, 0.0, 100000});
    ASSERT_GT(r.split, 0u);
    ASSERT_FALSE(mesh.hanging.empty());
    std::vector<Radiosity> uniform(mesh.elements.size(), Rgb(2.0));
    for (auto& v : vertexRadiosity(mesh, uniform))
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(v[c], 2.0, 1e-12);
}

TEST(VertexRadiosity, NeverAveragesAcrossSurfaces) {
    // One value per surface: each vertex must carry exactly its surface's value, even on the
    // edges where the floor meets the walls (vertices there are not shared).
    Scene s = cornellBox();
    Mesh mesh = meshScene(s, {0, 60});
    std::vector<Radiosity> B(mesh.elements.size());
    for (size_t i = 0; i < B.size(); ++i) B[i] = Rgb(double(mesh.elements[i].surface + 1));
    auto V = vertexRadiosity(mesh, B);
    for (auto& e : mesh.elements)
        for (int k = 0; k < e.cornerCount; ++k)
            EXPECT_NEAR(V[size_t(e.corners[size_t(k)])].r, double(e.surface + 1), 1e-12);
}

TEST(VertexRadiosity, TVerticesInterpolateAlongTheCoarseEdge) {
    // A field linear in x is reproduced exactly by Gouraud interpolation, so after refinement
    // each T-vertex must read the value that the coarse neighbour's edge interpolates there:
    // (1 - t) V(from) + t V(to), and inherited element values keep the field linear.
    Mesh mesh = meshScene(twoSquares(), {0, 0.25});
    std::vector<Radiosity> step(mesh.elements.size());
    for (size_t i = 0; i < step.size(); ++i)
        step[i] = Rgb(mesh.elements[i].centre.x < 0.5 ? 1.0 : 2.0);
    subdivide(mesh, step, {0.1, 0.0, 100000});
    ASSERT_FALSE(mesh.hanging.empty());
    std::vector<Radiosity> B(mesh.elements.size());
    for (size_t i = 0; i < B.size(); ++i)
        B[i] = Rgb(1.0 + mesh.elements[i].centre.x * mesh.elements[i].centre.y);
    auto V = vertexRadiosity(mesh, B);
    for (auto& h : mesh.hanging) {
        const point3 p = mesh.vertices[size_t(h.vertex)];
        const point3 expected =
            (1 - h.t) * mesh.vertices[size_t(h.from)] + h.t * mesh.vertices[size_t(h.to)];
        EXPECT_LT(glm::length(p - expected), 1e-12); // the vertex is where t says, on the edge
        EXPECT_NEAR(V[size_t(h.vertex)].r,
                    (1 - h.t) * V[size_t(h.from)].r + h.t * V[size_t(h.to)].r, 1e-12);
    }
}

TEST(DisplayMesh, DrawsThroughEveryTVertex) {
    // The display mesh of a refined mesh has no T-vertex left (each element with T-vertices on
    // its edges becomes a fan through them), keeps every element's area, and maps back to it.
    const AdaptiveCornell& c = adaptiveCornell();
    ASSERT_FALSE(c.mesh.hanging.empty());
    DisplayMesh d = conformingDisplayMesh(c.mesh);
    Mesh check = d.mesh;
    findHangingVertices(check);
    EXPECT_TRUE(check.hanging.empty()) << check.hanging.size() << " T-vertices left";
    std::vector<double> area(c.mesh.elements.size(), 0.0);
    for (size_t i = 0; i < d.mesh.elements.size(); ++i)
        area[size_t(d.elementOf[i])] += d.mesh.elements[i].area;
    for (size_t i = 0; i < area.size(); ++i)
        EXPECT_NEAR(area[i], c.mesh.elements[i].area, 1e-9 * c.mesh.elements[i].area);
    EXPECT_EQ(d.mesh.vertices.size(), c.mesh.vertices.size() + d.centreOf.size());
    // A uniform field stays uniform at the added centres (no seam there either).
    std::vector<Radiosity> uniform(c.mesh.vertices.size(), Rgb(2.0));
    for (auto& v : d.vertexValues(uniform, c.mesh)) EXPECT_NEAR(v.r, 2.0, 1e-12);
}

namespace {

// The first of the two unit squares cut into 2 x 2 elements, its left column at `left`, its
// right column at `right` (each band), the other square uniform; subdivided once at `threshold`.
// Returns the elements split.
int splitsBetweenColumns(double left, double right, double threshold) {
    Mesh mesh = meshScene(twoSquares(), {0, 0.5});
    std::vector<Radiosity> B(mesh.elements.size(), Radiosity(1));
    for (size_t i = 0; i < B.size(); ++i)
        if (mesh.elements[i].surface == 0)
            B[i] = Radiosity(mesh.elements[i].centre.x < 0.5 ? left : right);
    return subdivide(mesh, B, {threshold, 0.0, 100000}).split;
}

} // namespace

// The criterion is relative to the brighter of the two: 1 and 1.5 differ by a third of 1.5, under
// 0.4, so nothing is split (measured against the darker they would differ by a half).
TEST(Adaptive, ThresholdIsAFractionOfTheBrighterNeighbour) {
    EXPECT_EQ(splitsBetweenColumns(1.0, 1.5, 0.4), 0);
    EXPECT_EQ(splitsBetweenColumns(1.0, 1.5, 0.3), 4); // both columns of the first square
}

// A lit element beside a black one differs by the whole of the brighter: both are split at any
// threshold below 1 (the darker's radiosity, 0, gives no scale).
TEST(Adaptive, ALitElementBesideABlackOneIsSplit) {
    EXPECT_EQ(splitsBetweenColumns(0.0, 1.0, 0.9), 4);
    EXPECT_EQ(splitsBetweenColumns(0.0, 0.0, 0.9), 0);
}
