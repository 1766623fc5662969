#include "core/geometry/tangent_frame.h"

#include <cmath>

namespace rad {

vec3 TangentFrame::toLocal(const point3& world) const {
    vec3 d = world - origin;
    return {glm::dot(d, u), glm::dot(d, v), glm::dot(d, n)};
}

point3 TangentFrame::toWorld(const vec3& local) const {
    return origin + local.x * u + local.y * v + local.z * n;
}

TangentFrame tangentFrame(const point3& p, const vec3& normal, double angle) {
    TangentFrame f;
    f.origin = p;
    f.n = glm::normalize(normal);
    vec3 a = std::abs(f.n.x) <= std::abs(f.n.y) && std::abs(f.n.x) <= std::abs(f.n.z)
                 ? vec3{1, 0, 0}
             : std::abs(f.n.y) <= std::abs(f.n.z) ? vec3{0, 1, 0}
                                                  : vec3{0, 0, 1};
    vec3 u = glm::normalize(a - glm::dot(a, f.n) * f.n);
    vec3 v = glm::cross(f.n, u);
    f.u = std::cos(angle) * u + std::sin(angle) * v;
    f.v = glm::cross(f.n, f.u);
    return f;
}

} // namespace rad
