// The display (course step 8): what the float target holds is the radiance B/pi of the element
// or vertex values, flat shading is constant per element, Gouraud reproduces an affine function
// of position, a uniform surface shows no seam, and the window's tone map agrees with the CPU's.
#include "core/display/camera_matrices.h"
#include "core/mesh/mesh.h"
#include "core/scene/large_scenes.h"
#include "gl/default_framebuffer.h"
#include "gl/large_scene_renderer.h"
#include "gl/scene_renderer.h"
#include "shell/common/headless.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace rad;

namespace {

// The unit square z = 0, x and y in [0,1], facing +z, cut into n x n elements.
Mesh unitSquare(int n) {
    Scene s;
    s.addMaterial(Material{"grey", {0.5, 0.5, 0.5}, {0, 0, 0}});
    s.addSurface("square", 0, {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}});
    return meshScene(s, {0, 1.0 / n});
}

// Looks straight at the square's centre from +z, so it fills the middle of the image.
Camera frontCamera() {
    Camera c;
    c.eye = {0.5, 0.5, 2.0};
    c.target = {0.5, 0.5, 0.0};
    c.fovYDegrees = 40;
    return c;
}

// Where the ray through the centre of pixel (x, y) (top row first) meets the plane z = 0.
point3 hitOnSquare(const Camera& c, int w, int h, int x, int y) {
    glm::dmat4 worldFromClip = glm::inverse(clipFromWorld(c, double(w) / h, DepthRange{0.1, 10}));
    double nx = (x + 0.5) / w * 2 - 1, ny = 1 - (y + 0.5) / h * 2;
    glm::dvec4 a = worldFromClip * glm::dvec4(nx, ny, -1, 1),
               b = worldFromClip * glm::dvec4(nx, ny, 1, 1);
    point3 p = point3(a) / a.w, q = point3(b) / b.w;
    double t = p.z / (p.z - q.z);
    return p + t * (q - p);
}

bool wellInside(const point3& p, double margin) {
    return p.x > margin && p.x < 1 - margin && p.y > margin && p.y < 1 - margin;
}

constexpr int W = 160, H = 120;
// One pixel at this distance spans about 2·tan(20°)·2/120 = 0.012 units: stay 2 pixels inside.
constexpr double margin = 0.03;

} // namespace

TEST(SceneRenderer, UniformQuadReadsBackExactRadianceInTheFloatTarget) {
    const auto ctx = makeHeadlessContext(W, H);
    Mesh m = unitSquare(4);
    SceneRenderer r(m);
    const Rgb B{3.0, 1.5, 0.75}; // W/m²
    r.setElementValues(std::vector<Rgb>(m.elements.size(), B));
    r.setVertexValues(std::vector<Rgb>(m.vertices.size(), B));
    Camera c = frontCamera();
    for (Shading shading : {Shading::flat, Shading::gouraud}) {
        SceneStyle style;
        style.shading = shading;
        ImageF img = renderRadiance(r, c, W, H, style);
        int covered = 0;
        float first = -1;
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                point3 p = hitOnSquare(c, W, H, x, y);
                const float* px = img.at(x, y);
                if (wellInside(p, margin)) {
                    ++covered;
                    // Float storage of B and of 1/pi, one product: within 2 float ulps (2.4e-7).
                    for (int k = 0; k < 3; ++k) ASSERT_NEAR(px[k], B[k] / pi, 3e-7 * B[k] / pi);
                    // No seam: every pixel of a uniform surface holds the very same value.
                    if (first < 0) first = px[0];
                    ASSERT_EQ(px[0], first) << x << "," << y;
                } else if (p.x < -margin || p.x > 1 + margin || p.y < -margin || p.y > 1 + margin) {
                    ASSERT_EQ(px[0] + px[1] + px[2], 0.f) << "background at " << x << "," << y;
                }
            }
        EXPECT_GT(covered, W * H / 4); // the square fills the middle of the view
    }
}

TEST(SceneRenderer, GouraudReproducesAnAffineFunctionOfPosition) {
    // Values that are affine in position (B = x + 2y per band) are reproduced exactly by linear
    // interpolation over any triangulation, so every pixel reads (x + 2y)/pi at its hit point.
    const auto ctx = makeHeadlessContext(W, H);
    Mesh m = unitSquare(3);
    SceneRenderer r(m);
    std::vector<Rgb> v;
    for (const point3& p : m.vertices) v.push_back(Rgb(p.x + 2 * p.y));
    r.setVertexValues(v);
    Camera c = frontCamera();
    ImageF img = renderRadiance(r, c, W, H, SceneStyle{});
    int checked = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            point3 p = hitOnSquare(c, W, H, x, y);
            if (!wellInside(p, margin)) continue;
            // Float interpolation and a sub-pixel sample offset: 1e-3 of the range (0..3)/pi.
            ASSERT_NEAR(img.at(x, y)[0], (p.x + 2 * p.y) / pi, 1e-3) << x << "," << y;
            ++checked;
        }
    EXPECT_GT(checked, 1000);
}

TEST(SceneRenderer, FlatIsConstantPerElementWhereGouraudIsContinuous) {
    const auto ctx = makeHeadlessContext(W, H);
    Mesh m = unitSquare(2);
    ASSERT_EQ(m.elements.size(), 4u);
    SceneRenderer r(m);
    std::vector<Rgb> ev;
    for (const Element& e : m.elements)
        ev.push_back(Rgb(1 + 2 * e.centre.x + 4 * e.centre.y)); // 2, 3, 4, 5
    r.setElementValues(ev);
    // Vertex values: the mean of the elements around each vertex (any continuous choice works).
    std::vector<Rgb> vv(m.vertices.size(), Rgb(0));
    std::vector<int> count(m.vertices.size(), 0);
    for (size_t e = 0; e < m.elements.size(); ++e)
        for (int k = 0; k < m.elements[e].cornerCount; ++k) {
            vv[size_t(m.elements[e].corners[size_t(k)])] += ev[e];
            count[size_t(m.elements[e].corners[size_t(k)])]++;
        }
    for (size_t i = 0; i < vv.size(); ++i) vv[i] /= count[i];
    r.setVertexValues(vv);
    Camera c = frontCamera();
    SceneStyle flat;
    flat.shading = Shading::flat;
    ImageF f = renderRadiance(r, c, W, H, flat), g = renderRadiance(r, c, W, H, SceneStyle{});
    // Flat: each pixel away from the element borders holds its own element's value.
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            point3 p = hitOnSquare(c, W, H, x, y);
            if (!wellInside(p, margin) || std::abs(p.x - 0.5) < margin ||
                std::abs(p.y - 0.5) < margin)
                continue;
            double expected = 1 + 2 * (p.x < 0.5 ? 0.25 : 0.75) + 4 * (p.y < 0.5 ? 0.25 : 0.75);
            ASSERT_NEAR(f.at(x, y)[0], expected / pi, 1e-6) << x << "," << y;
        }
    // Along the middle row, flat jumps by (3-2)/pi where x crosses 0.5; Gouraud changes by at
    // most its slope times a pixel (values vary by < 3 over the square, < 0.012 units a pixel).
    int y = H / 2 + 10; // in the lower half of the square (y < 0.5 in world: rows below the middle)
    double flatJump = 0, gouraudStep = 0;
    for (int x = 1; x < W; ++x) {
        if (!wellInside(hitOnSquare(c, W, H, x, y), margin) ||
            !wellInside(hitOnSquare(c, W, H, x - 1, y), margin))
            continue;
        flatJump = std::max(flatJump, double(std::abs(f.at(x, y)[0] - f.at(x - 1, y)[0])));
        gouraudStep = std::max(gouraudStep, double(std::abs(g.at(x, y)[0] - g.at(x - 1, y)[0])));
    }
    EXPECT_NEAR(flatJump, 1 / pi, 1e-6);
    EXPECT_LT(gouraudStep,
              6 * 0.012 / pi); // at most the steepest slope (|dB/dx| <= 6 here) times a pixel
}

TEST(SceneRenderer, WindowToneMapAgreesWithTheCpuToneMap) {
    const auto ctx = makeHeadlessContext(W, H);
    Mesh m = unitSquare(3);
    SceneRenderer r(m);
    std::vector<Rgb> ev;
    for (const Element& e : m.elements)
        ev.push_back(Rgb(0.2 + e.centre.x, 0.1 + e.centre.y, 0.5) * 2.0);
    r.setElementValues(ev);
    Camera c = frontCamera();
    SceneStyle style;
    style.shading = Shading::flat;
    style.tonemap.exposure = 1.7;
    Image8 cpu = renderImage(r, c, W, H, style);
    bindDefaultFramebuffer();
    glViewport(0, 0, W, H);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    r.draw(clipFromWorld(c, double(W) / H, depthRangeFor(c, r.bounds())), style);
    Image8 gpu = ctx->readPixels();
    int worst = 0;
    for (size_t i = 0; i < gpu.rgba.size(); ++i)
        worst = std::max(worst, std::abs(int(gpu.rgba[i]) - int(cpu.rgba[i])));
    EXPECT_LE(worst, 1); // the same formula, float against double: one 8-bit step at most
    // And the CPU tone map is the sRGB curve: a mid element reads what core/display/tonemap.h says.
    const std::uint8_t* mid = cpu.at(W / 2, H / 2);
    EXPECT_EQ(mid[2], toByte(1.0 / pi, style.tonemap));
}

TEST(SceneRenderer, FalseColourShowsTheScaleColourOfTheValue) {
    const auto ctx = makeHeadlessContext(W, H);
    Mesh m = unitSquare(2);
    SceneRenderer r(m);
    r.setElementValues(std::vector<Rgb>(m.elements.size(), Rgb(0.1)));
    SceneStyle style;
    style.shading = Shading::flat;
    style.falseColour = true;
    style.scale = ColourScale{0.001, 10, true}; // 0.1 sits at 2/4 of the four decades
    Image8 img = renderImage(r, frontCamera(), W, H, style);
    Rgb expected = scaleColour(0.5);
    const std::uint8_t* px = img.at(W / 2, H / 2);
    // The shader samples a 256-entry table linearly: within 2 steps of the exact colour.
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(px[k], expected[k] * 255, 2.0);
}

TEST(SceneRenderer, WireframeDrawsTheElementOutlines) {
    const auto ctx = makeHeadlessContext(W, H);
    Mesh m = unitSquare(2);
    SceneRenderer r(m);
    Camera c = frontCamera();
    SceneStyle style;
    style.wireframe = true;
    style.wireColour = {1, 1, 1};
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    r.draw(clipFromWorld(c, double(W) / H, depthRangeFor(c, r.bounds())), style);
    Image8 img = ctx->readPixels();
    // The values are zero, so the fill is black; the vertical middle edge x = 0.5 is white, and
    // so is some pixel within one of the middle column on each row of the square (away from the
    // horizontal middle edge y = 0.5, the rest of a row stays black).
    int rowsWithLine = 0, rows = 0;
    for (int y = 0; y < H; ++y) {
        point3 p = hitOnSquare(c, W, H, W / 2, y);
        if (!wellInside(p, margin)) continue;
        ++rows;
        bool white = false;
        for (int x = W / 2 - 1; x <= W / 2 + 1; ++x) white |= img.at(x, y)[0] == 255;
        rowsWithLine += white;
        if (std::abs(p.y - 0.5) > margin) {
            EXPECT_EQ(img.at(W / 2 - 10, y)[0], 0); // off the x = 0.5 line
        }
    }
    EXPECT_GT(rows, 20);
    EXPECT_EQ(rowsWithLine, rows);
}

TEST(SceneRenderer, RefusesValuesOfTheWrongSize) {
    const auto ctx = makeHeadlessContext(16, 16);
    Mesh m = unitSquare(2);
    SceneRenderer r(m);
    EXPECT_THROW(r.setElementValues(std::vector<Rgb>(3)), std::invalid_argument);
    EXPECT_THROW(r.setVertexValues(std::vector<Rgb>(m.vertices.size() + 1)), std::invalid_argument);
}

// The level of detail for walking through large scenes (core/display/display_lod.h), as drawn: from
// the cathedral's own camera (cathedral:12, 54k elements, many under a pixel far down the nave),
// the image with blocks of up to 3 pixels merged must be the full image but for pixel-sized detail,
// and must have no hole. (Outlines that skip their neighbours' corners leave 2 holes here.)
TEST(SceneRenderer, LevelOfDetailDrawsTheSameSurfaceWithFewerTriangles) {
    const int w = 640, h = 360;
    const auto ctx = makeHeadlessContext(w, h);
    const Scene scene = cathedral(12);
    const Mesh m = meshScene(scene, {0, 0.5});
    LargeSceneRenderer r(m);
    std::vector<Rgb> ev(m.elements.size()), vv(m.vertices.size());
    for (size_t i = 0; i < ev.size(); ++i) // positive everywhere, so a hole reads as zero
        ev[i] = Rgb(2 + std::sin(m.elements[i].centre.x / 3),
                    2 + std::cos(m.elements[i].centre.z / 5), 1);
    for (size_t i = 0; i < vv.size(); ++i)
        vv[i] = Rgb(2 + std::sin(m.vertices[i].x / 3), 2 + std::cos(m.vertices[i].z / 5), 1);
    r.setElementValues(ev);
    r.setVertexValues(vv);
    for (Shading shading : {Shading::flat, Shading::gouraud}) {
        LargeSceneStyle full;
        full.shading = shading;
        LargeSceneStyle lod = full;
        lod.lodPixels = 3;
        const ImageF a = renderRadiance(r, scene.viewCamera(), w, h, full);
        const int all = r.lastDraw().triangles;
        const ImageF b = renderRadiance(r, scene.viewCamera(), w, h, lod);
        const int drawn = r.lastDraw().triangles;
        EXPECT_LT(drawn, all * 9 / 10) << "the level of detail merged almost nothing";
        EXPECT_GT(r.lastDraw().mergedElements, 0);
        int holes = 0, far = 0;
        double sum = 0, diff = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const float* p = a.at(x, y);
                const float* q = b.at(x, y);
                const bool covered = p[0] > 0, coveredLod = q[0] > 0;
                if (covered && !coveredLod) ++holes;
                for (int c = 0; c < 3; ++c) {
                    sum += p[c];
                    diff += std::abs(q[c] - p[c]);
                    if (std::abs(q[c] - p[c]) > 0.25 * p[c]) ++far;
                }
            }
        std::printf("%s: %d of %d triangles, %d elements merged; holes %d, mean difference "
                    "%.4f, values off by a quarter %d of %d\n",
                    shading == Shading::flat ? "flat" : "Gouraud", drawn, all,
                    r.lastDraw().mergedElements, holes, diff / sum, far, 3 * w * h);
        // No pixel the full mesh covers is left empty: the merged outlines meet their
        // neighbours vertex to vertex.
        EXPECT_EQ(holes, 0);
        // Blocks are at most 3 pixels a side, so only pixel-scale detail changes: on average
        // under 1% of the radiance, and few values off by a quarter.
        EXPECT_LT(diff / sum, 0.01);
        EXPECT_LT(far, w * h * 3 / 100);
    }
}
