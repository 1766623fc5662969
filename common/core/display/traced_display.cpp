#include "core/display/traced_display.h"

#include "core/base/parallel_for.h"
#include "core/display/camera_matrices.h"
#include "core/geometry/ray_caster.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rad {

namespace {

// Barycentric weights of p (on the triangle's plane) in triangle (a, b, c).
vec3 barycentric(const point3& p, const point3& a, const point3& b, const point3& c) {
    const vec3 u = b - a, v = c - a, w = p - a;
    const double uu = glm::dot(u, u), uv = glm::dot(u, v), vv = glm::dot(v, v);
    const double wu = glm::dot(w, u), wv = glm::dot(w, v);
    const double det = uu * vv - uv * uv;
    if (!(det > 0)) return {1, 0, 0}; // a flat triangle: its first corner
    const double s = (vv * wu - uv * wv) / det, t = (uu * wv - uv * wu) / det;
    return {1 - s - t, s, t};
}

// The Gouraud value at p of element `el`: the fan triangle (0, k, k + 1) that holds p (the one
// whose smallest weight is largest, for a point on a shared edge or just outside by rounding).
Rgb gouraudValue(const Mesh& mesh, const Element& el, const point3& p,
                 const std::vector<Rgb>& vertexValues) {
    auto vertex = [&](int k) { return mesh.vertices[size_t(el.corners[size_t(k)])]; };
    int best = 1;
    vec3 weights{1, 0, 0};
    double bestMin = -1e300;
    for (int k = 1; k + 1 < el.cornerCount; ++k) {
        const vec3 w = barycentric(p, vertex(0), vertex(k), vertex(k + 1));
        const double lowest = std::min({w.x, w.y, w.z});
        if (lowest > bestMin) bestMin = lowest, best = k, weights = w;
    }
    // Clamped to the triangle, as a rasteriser never extrapolates
    weights = glm::max(weights, vec3(0.0));
    weights /= weights.x + weights.y + weights.z;
    auto value = [&](int k) { return vertexValues[size_t(el.corners[size_t(k)])]; };
    return value(0) * weights.x + value(best) * weights.y + value(best + 1) * weights.z;
}

void checkSize(size_t got, size_t want, const char* what) {
    if (got != want)
        throw std::invalid_argument(std::string("traceDisplay: ") + what + " has " +
                                    std::to_string(got) + " values, the mesh " +
                                    std::to_string(want));
}

} // namespace

TracedDisplay traceDisplay(const Mesh& mesh, const std::vector<Rgb>& elementValues,
                           const std::vector<Rgb>& vertexValues, const Camera& camera, int width,
                           int height, const TracedDisplayStyle& style) {
    if (style.gouraud)
        checkSize(vertexValues.size(), mesh.vertices.size(), "vertexValues");
    else
        checkSize(elementValues.size(), mesh.elements.size(), "elementValues");
    TracedDisplay out{ImageF(width, height), std::vector<int>(size_t(width) * size_t(height), -1)};
    if (mesh.elements.empty() || width <= 0 || height <= 0) return out;

    Bounds bounds;
    for (const point3& p : mesh.vertices) bounds.add(p);
    const DepthRange depth = depthRangeFor(camera, bounds);
    const RayCaster caster(elementPolygons(mesh));
    // The view's axes in the world: a pixel's ray is forward + x right + y up, its t the depth
    // along the view direction, so (near, far) is the GL display's clipping
    const glm::dmat4 worldFromView = glm::inverse(viewFromWorld(camera));
    const vec3 right(worldFromView[0]), up(worldFromView[1]), forward(-worldFromView[2]);
    const double tanY = std::tan(glm::radians(camera.fovYDegrees) / 2);
    const double tanX = tanY * double(width) / double(height);

    parallelFor(
        size_t(height),
        [&](size_t row) {
            // Row 0 is the top: window y = height - 1 - row, sampled at its centre
            const double y = 1 - 2 * (double(row) + 0.5) / double(height);
            for (int col = 0; col < width; ++col) {
                const double x = 2 * (double(col) + 0.5) / double(width) - 1;
                const vec3 d = forward + right * (x * tanX) + up * (y * tanY);
                const std::optional<RayHit> hit =
                    caster.intersect(camera.eye, d, depth.near, depth.far);
                if (!hit) continue;
                const size_t pixel = row * size_t(width) + size_t(col);
                const Element& el = mesh.elements[size_t(hit->polygon)];
                const Rgb v = style.gouraud
                                  ? gouraudValue(mesh, el, camera.eye + d * hit->t, vertexValues)
                                  : elementValues[size_t(hit->polygon)];
                out.element[pixel] = hit->polygon;
                float* rgb = &out.radiance.rgb[3 * pixel];
                rgb[0] = float(v.r * style.valueToRadiance);
                rgb[1] = float(v.g * style.valueToRadiance);
                rgb[2] = float(v.b * style.valueToRadiance);
            }
        },
        4);
    return out;
}

} // namespace rad
