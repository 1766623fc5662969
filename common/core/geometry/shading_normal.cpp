#include "core/geometry/shading_normal.h"

#include <algorithm>

namespace rad {

namespace {

// The fan triangle (0, k, k + 1) whose smallest weight of x is largest, and those weights.
size_t bestFan(const std::vector<point3>& vs, const vec3& n, const point3& x, glm::dvec3& w) {
    size_t best = 1;
    double bestMin = -1e300;
    for (size_t k = 1; k + 1 < vs.size(); ++k) {
        const glm::dvec3 wk = barycentric(x, vs[0], vs[k], vs[k + 1], n);
        const double m = std::min({wk.x, wk.y, wk.z});
        if (m > bestMin) bestMin = m, best = k, w = wk;
        if (m >= 0) break;
    }
    return best;
}

} // namespace

glm::dvec3 barycentric(const point3& x, const point3& a, const point3& b, const point3& c,
                       const vec3& n) {
    const double area = glm::dot(glm::cross(b - a, c - a), n);
    if (area == 0) return {1.0 / 3, 1.0 / 3, 1.0 / 3};
    const double u = glm::dot(glm::cross(c - b, x - b), n) / area;
    const double v = glm::dot(glm::cross(a - c, x - c), n) / area;
    return {u, v, 1 - u - v};
}

vec3 interpolatedNormal(const std::vector<point3>& vertices, const std::vector<vec3>& normals,
                        const vec3& geometric, const point3& x) {
    if (normals.size() != vertices.size() || vertices.size() < 3) return geometric;
    glm::dvec3 w(1.0 / 3);
    const size_t k = bestFan(vertices, geometric, x, w);
    w = glm::clamp(w, 0.0, 1.0);
    const vec3 n = w.x * normals[0] + w.y * normals[k] + w.z * normals[k + 1];
    const double length = glm::length(n);
    if (!(length > 1e-6 * (w.x + w.y + w.z))) return geometric;
    return n / length;
}

double fanInsideness(const std::vector<point3>& vertices, const vec3& geometric, const point3& x) {
    if (vertices.size() < 3) return -1e300;
    glm::dvec3 w(0);
    bestFan(vertices, geometric, x, w);
    return std::min({w.x, w.y, w.z});
}

} // namespace rad
