#include "core/render/specular_bounce.h"

#include "core/base/random.h"
#include "core/render/path_tracer.h"

#include <algorithm>
#include <cmath>

namespace rad {

vec3 facingShadingNormal(const vec3& d, const vec3& ng, const vec3& ns) {
    const double side = glm::dot(d, ng) < 0 ? 1.0 : -1.0;
    const vec3 ngf = side * ng, nsf = side * ns;
    // ns must lean less than 90 degrees from ng and face the incoming ray.
    if (!(glm::dot(nsf, ngf) > 0) || !(glm::dot(d, nsf) < 0) || !isFinite(nsf)) return ngf;
    return nsf;
}

vec3 mirrorDirection(const vec3& d, const vec3& ng, const vec3& ns) {
    const double side = glm::dot(d, ng) < 0 ? 1.0 : -1.0;
    const vec3 n = facingShadingNormal(d, ng, ns);
    const vec3 r = glm::normalize(d - 2 * glm::dot(d, n) * n);
    if (glm::dot(r, side * ng) > 0) return r;
    const vec3 g = side * ng;
    return glm::normalize(d - 2 * glm::dot(d, g) * g);
}

namespace {

GlassSplit splitAbout(const vec3& d, const vec3& n, bool entering, double ior) {
    GlassSplit s;
    s.entering = entering;
    const double cosIn = std::clamp(-glm::dot(d, n), 0.0, 1.0);
    const double eta = entering ? 1 / ior : ior;
    s.reflectance = fresnelDielectric(cosIn, eta);
    s.reflected = glm::normalize(d + 2 * cosIn * n);
    if (s.reflectance < 1) s.refracted = refractDirection(d, n, eta, cosIn);
    return s;
}

} // namespace

GlassSplit glassSplit(const vec3& d, const vec3& ng, const vec3& ns, double ior) {
    const bool entering = glm::dot(d, ng) < 0;
    const vec3 ngf = entering ? ng : -ng;
    const GlassSplit s = splitAbout(d, facingShadingNormal(d, ng, ns), entering, ior);
    const bool reflectedOk = glm::dot(s.reflected, ngf) > 0;
    const bool refractedOk = s.reflectance >= 1 || glm::dot(s.refracted, ngf) < 0;
    if (reflectedOk && refractedOk) return s;
    return splitAbout(d, ngf, entering, ior);
}

vec3 phongLobeDirection(const vec3& r, double exponent, double u1, double u2) {
    const double c = std::pow(u1, 1 / (exponent + 1)), s = std::sqrt(std::max(0.0, 1 - c * c));
    const double phi = 2 * pi * u2;
    const ShadingBasis b = shadingBasis(r);
    return glm::normalize(s * std::cos(phi) * b.t1 + s * std::sin(phi) * b.t2 + c * r);
}

double phongLobeWeight(const vec3& w, const vec3& ngf, const vec3& nsf, double exponent) {
    if (!(glm::dot(w, ngf) > 0)) return 0;
    return (exponent + 2) / (exponent + 1) * std::max(0.0, glm::dot(w, nsf));
}

double phongLobeValue(const vec3& w, const vec3& r, double exponent) {
    const double c = glm::dot(w, r);
    return c > 0 ? (exponent + 2) / (2 * pi) * std::pow(c, exponent) : 0;
}

} // namespace rad
