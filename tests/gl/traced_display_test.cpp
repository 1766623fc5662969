// The display drawn on the CPU (core/display/traced_display.h) against the GL display
// (gl/scene_renderer.h) of the same mesh and values: the same picture pixel for pixel, except
// where a pixel's neighbourhood crosses from one flat piece of the scene to another (silhouettes,
// folds, the image's background), where a rasteriser and a ray may pick different sides.
#include "core/display/traced_display.h"
#include "core/mesh/mesh.h"
#include "core/scene/builtin_scenes.h"
#include "gl/scene_renderer.h"
#include "shell/common/headless.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace rad;

namespace {

constexpr int W = 128, H = 128;

Camera cornellCamera() {
    Camera c;
    c.eye = {278, 273, -800};
    c.target = {278, 273, 0};
    c.fovYDegrees = 39.3077;
    return c;
}

// Values that vary smoothly but not affinely over the box, different in each band, so that an
// interpolation in the wrong triangle or at the wrong point shows.
Rgb field(const point3& p) {
    return Rgb(1 + 0.5 * std::sin(p.x / 97), 1 + 0.5 * std::cos(p.y / 61),
               1 + 0.4 * std::sin((p.x + p.z) / 83));
}

// Whether the 3x3 neighbourhood of (x, y) lies on one flat piece of one surface (no silhouette,
// fold or background in it); `sameElement`: on one element too.
bool interior(const TracedDisplay& t, const Mesh& mesh, int x, int y, bool sameElement) {
    if (x < 1 || y < 1 || x > W - 2 || y > H - 2) return false;
    const int e = t.element[size_t(y * W + x)];
    if (e < 0) return false;
    const Element& el = mesh.elements[size_t(e)];
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int n = t.element[size_t((y + dy) * W + x + dx)];
            if (n < 0) return false;
            const Element& other = mesh.elements[size_t(n)];
            if (other.surface != el.surface || other.plane != el.plane) return false;
            if (sameElement && n != e) return false;
        }
    return true;
}

struct Agreement {
    int compared = 0, outside = 0;
    double worst = 0;
};

// Per pixel: the largest relative difference of the two images over the interior pixels, and how
// many differ by more than `tolerance`.
Agreement agreement(const ImageF& gl, const TracedDisplay& cpu, const Mesh& mesh, bool sameElement,
                    double tolerance) {
    Agreement a;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            if (!interior(cpu, mesh, x, y, sameElement)) continue;
            ++a.compared;
            double worst = 0;
            for (int c = 0; c < 3; ++c) {
                const double g = gl.at(x, y)[c], r = cpu.radiance.at(x, y)[c];
                worst = std::max(worst, std::fabs(g - r) / std::max(std::fabs(g), 1e-30));
            }
            a.worst = std::max(a.worst, worst);
            if (worst > tolerance) ++a.outside;
        }
    return a;
}

} // namespace

// Gouraud: the vertex values interpolated in the same fan triangles. Both interpolate at the
// pixel's centre; the GPU in float (24-bit mantissa, its perspective division included), so a
// few parts in 1e5 of a value near 1.
TEST(TracedDisplay, GouraudMatchesTheGlDisplayAwayFromSilhouettes) {
    const auto ctx = makeHeadlessContext(W, H);
    const Mesh mesh = meshScene(cornellBox(), {0, 40});
    std::vector<Rgb> vertexValues;
    for (const point3& p : mesh.vertices) vertexValues.push_back(field(p));
    SceneRenderer renderer(mesh);
    renderer.setVertexValues(vertexValues);
    SceneStyle style;
    const ImageF gl = renderRadiance(renderer, cornellCamera(), W, H, style);
    const TracedDisplay cpu = traceDisplay(mesh, {}, vertexValues, cornellCamera(), W, H);

    const Agreement a = agreement(gl, cpu, mesh, false, 1e-4);
    EXPECT_GT(a.compared, W * H * 7 / 10); // most of the picture is inside a flat piece
    EXPECT_EQ(a.outside, 0) << "worst " << a.worst;
}

// Flat: each element's own value, the same element found wherever the pixel's neighbours are on
// it too (on an element's edge the two may choose either side).
TEST(TracedDisplay, FlatMatchesTheGlDisplayInsideEachElement) {
    const auto ctx = makeHeadlessContext(W, H);
    const Mesh mesh = meshScene(cornellBox(), {0, 40});
    std::vector<Rgb> elementValues;
    for (const Element& el : mesh.elements) elementValues.push_back(field(el.centre));
    SceneRenderer renderer(mesh);
    renderer.setElementValues(elementValues);
    SceneStyle style;
    style.shading = Shading::flat;
    const ImageF gl = renderRadiance(renderer, cornellCamera(), W, H, style);
    TracedDisplayStyle flat;
    flat.gouraud = false;
    const TracedDisplay cpu = traceDisplay(mesh, elementValues, {}, cornellCamera(), W, H, flat);

    const Agreement a = agreement(gl, cpu, mesh, true, 1e-6);
    EXPECT_GT(a.compared, W * H / 8); // elements of about 6 pixels: a third of them inside
    EXPECT_EQ(a.outside, 0) << "worst " << a.worst;
}

// The background stays black, and every pixel the CPU finds no element for is black in GL too.
TEST(TracedDisplay, EmptyPixelsAreBlackInBoth) {
    const auto ctx = makeHeadlessContext(W, H);
    const Mesh mesh = meshScene(cornellBox(), {0, 80});
    std::vector<Rgb> vertexValues(mesh.vertices.size(), Rgb(2.0));
    SceneRenderer renderer(mesh);
    renderer.setVertexValues(vertexValues);
    Camera wide = cornellCamera();
    wide.fovYDegrees = 70; // the box's outside edges and the background in view
    const ImageF gl = renderRadiance(renderer, wide, W, H, SceneStyle{});
    const TracedDisplay cpu = traceDisplay(mesh, {}, vertexValues, wide, W, H);
    int empty = 0, disagree = 0;
    for (int y = 1; y < H - 1; ++y)
        for (int x = 1; x < W - 1; ++x) {
            bool allEmpty = true;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    allEmpty &= cpu.element[size_t((y + dy) * W + x + dx)] < 0;
                }
            if (!allEmpty) continue;
            ++empty;
            if (gl.at(x, y)[0] != 0.f || cpu.radiance.at(x, y)[0] != 0.f) ++disagree;
        }
    EXPECT_GT(empty, 100);
    EXPECT_EQ(disagree, 0);
}
