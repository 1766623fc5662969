#include "core/render/path_tracer.h"

#include "core/base/parallel_for.h"
#include "core/base/random.h"
#include "core/base/stopwatch.h"
#include "core/geometry/shading_normal.h"
#include "core/render/render_rows.h"
#include "core/render/specular_bounce.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

namespace rad {

namespace {

point3 pointInConvex(const Polygon& p, double u, double v, double w) {
    // A triangle of the fan by area (u), then a uniform point in it (v, w).
    const auto& vs = p.vertices;
    double total = 0;
    for (size_t f = 1; f + 1 < vs.size(); ++f)
        total += glm::length(glm::cross(vs[f] - vs[0], vs[f + 1] - vs[0]));
    double pick = u * total;
    size_t f = 1;
    for (; f + 2 < vs.size(); ++f) {
        const double a = glm::length(glm::cross(vs[f] - vs[0], vs[f + 1] - vs[0]));
        if (pick < a) break;
        pick -= a;
    }
    const double r1 = std::sqrt(v);
    return (1 - r1) * vs[0] + r1 * (1 - w) * vs[f] + r1 * w * vs[f + 1];
}

bool isSpecular(const Specular& sp) {
    return sp.kind == SpecularKind::mirror || sp.kind == SpecularKind::glass;
}

} // namespace

double fresnelDielectric(double cosIn, double eta) {
    // eta = n_incident / n_transmitted; cosIn > 0 on the incident side.
    const double sin2t = eta * eta * (1 - cosIn * cosIn);
    if (sin2t >= 1) return 1; // total internal reflection
    const double cosT = std::sqrt(1 - sin2t);
    const double rs = (eta * cosIn - cosT) / (eta * cosIn + cosT);
    const double rp = (cosIn - eta * cosT) / (cosIn + eta * cosT);
    return 0.5 * (rs * rs + rp * rp);
}

vec3 refractDirection(const vec3& d, const vec3& n, double eta, double cosIn) {
    const double cosT = std::sqrt(std::max(0.0, 1 - eta * eta * (1 - cosIn * cosIn)));
    return glm::normalize(eta * d + (eta * cosIn - cosT) * n);
}

PathTracer::PathTracer(const Scene& scene)
    : scene_(scene), polys_(scenePolygons(scene)), caster_(polys_.polygons) {
    double cumulative = 0;
    for (size_t i = 0; i < polys_.polygons.size(); ++i) {
        const Material& m = scene.materialOf(scene.surfaces[size_t(polys_.surface[i])]);
        rho_.push_back(m.rho);
        emission_.push_back(m.emission);
        specular_.push_back(m.specular);
        const Surface& surface = scene.surfaces[size_t(polys_.surface[i])];
        normals_.push_back(surface.normalsOf(size_t(polys_.localPolygon[i])));
        if (m.emission.r > 0 || m.emission.g > 0 || m.emission.b > 0) {
            emitters_.push_back(int(i));
            cumulative += polys_.polygons[i].area;
            emitterCdf_.push_back(cumulative);
        }
    }
    scale_ = scene.bounds().diagonal();
}

bool PathTracer::throughSpecular(int& here, point3& x, vec3& d, Rgb& throughput, Rgb& total,
                                 std::uint64_t& s, double& rays) const {
    for (int bounce = 0; bounce < maxSpecularBounces; ++bounce) {
        const Specular& sp = specular_[size_t(here)];
        const Polygon& poly = polys_.polygons[size_t(here)];
        const vec3 n = poly.normal;
        // Reflection and refraction turn about the shading normal (specular_bounce.h).
        const vec3 ns = interpolatedNormal(poly.vertices, normals_[size_t(here)], n, x);
        const double dn = glm::dot(n, d);
        if (sp.kind == SpecularKind::mirror) {
            if (dn >= 0) return false; // the back of a mirror is black
            d = mirrorDirection(d, n, ns);
            throughput *= sp.ks;
        } else {
            const GlassSplit split = glassSplit(d, n, ns, sp.ior);
            if (uniform01(s) < split.reflectance) {
                d = split.reflected;
            } else {
                d = split.refracted;
                if (split.entering) throughput *= sp.tf;
            }
        }
        ++rays;
        const auto hit = caster_.intersect(x, d, 0, 1e30, here);
        if (!hit) return false;
        here = hit->polygon;
        x = x + hit->t * d;
        const bool front = glm::dot(polys_.polygons[size_t(here)].normal, d) < 0;
        if (!isSpecular(specular_[size_t(here)])) {
            if (!front) return false;
            total += throughput * emission_[size_t(here)];
            return true;
        }
    }
    return false;
}

Rgb PathTracer::reflectedLight(int here, point3 x, vec3 din, std::uint64_t& s, int maxDepth,
                               double& rays, bool specularAfterDiffuse) const {
    const double emitterArea = emitterCdf_.empty() ? 0 : emitterCdf_.back();
    Rgb total{0, 0, 0}, throughput{1, 1, 1};
    bool diffuseSeen = false; // a diffuse bounce on the path so far
    for (int depth = 0; depth < maxDepth; ++depth) {
        const Polygon& poly = polys_.polygons[size_t(here)];
        const vec3 n = poly.normal;
        const Specular& sp = specular_[size_t(here)];
        // A glossy surface: its lobe or its diffuse part, chosen at random in proportion to Ks
        // and rho (the paths the two-pass method computes have no glossy bounce after a diffuse
        // one: restricted, the lobe is only followed before).
        double pGlossy = 0;
        if (sp.kind == SpecularKind::glossy && (specularAfterDiffuse || !diffuseSeen)) {
            const double wd = maxBand(rho_[size_t(here)]), wg = maxBand(sp.ks);
            if (wg > 0) pGlossy = wg / (wd + wg);
        }
        if (pGlossy > 0 && uniform01(s) < pGlossy) {
            // One direction of the normalized Phong lobe (core/render/specular_bounce.h) about
            // the mirror direction of din; the light met along it counts whole, emitters
            // included (no light sample is taken for the lobe).
            const vec3 nsf = facingShadingNormal(
                din, n, interpolatedNormal(poly.vertices, normals_[size_t(here)], n, x));
            const vec3 r = mirrorDirection(din, n, nsf);
            const vec3 w = phongLobeDirection(r, sp.ns, uniform01(s), uniform01(s));
            const double lobe = phongLobeWeight(w, n, nsf, sp.ns);
            if (!(lobe > 0)) break;
            throughput *= sp.ks * (lobe / pGlossy);
            ++rays;
            const auto hit = caster_.intersect(x, w, 0, 1e30, here);
            if (!hit) break;
            int next = hit->polygon;
            point3 y = x + hit->t * w;
            vec3 dir = w;
            if (isSpecular(specular_[size_t(next)])) {
                if (!throughSpecular(next, y, dir, throughput, total, s, rays)) break;
            } else {
                if (glm::dot(polys_.polygons[size_t(next)].normal, w) >= 0) break;
                total += throughput * emission_[size_t(next)];
            }
            const double survive =
                std::min(1.0, std::max({throughput.r, throughput.g, throughput.b}));
            if (survive < 0.5) {
                if (uniform01(s) >= survive) break;
                throughput /= survive;
            }
            here = next, x = y, din = dir;
            continue;
        }
        throughput *= rho_[size_t(here)] / (1 - pGlossy);
        if (throughput.r <= 0 && throughput.g <= 0 && throughput.b <= 0) break;
        // Direct light: a point y uniform by area on the emitters.
        if (!emitters_.empty()) {
            const double pick = uniform01(s) * emitterArea;
            const size_t k = size_t(std::upper_bound(emitterCdf_.begin(), emitterCdf_.end(), pick) -
                                    emitterCdf_.begin());
            const int ei = emitters_[std::min(k, emitters_.size() - 1)];
            if (ei != here) {
                const Polygon& light = polys_.polygons[size_t(ei)];
                const point3 y = pointInConvex(light, uniform01(s), uniform01(s), uniform01(s));
                vec3 d = y - x;
                const double r2 = glm::dot(d, d), r = std::sqrt(r2);
                d /= r;
                const double cx = glm::dot(n, d), cy = -glm::dot(light.normal, d);
                if (cx > 0 && cy > 0) {
                    ++rays;
                    if (!caster_.occluded(x, d, 0, r * (1 - 1e-6), here, ei))
                        total += throughput * emission_[size_t(ei)] *
                                 (cx * cy / (pi * r2) * emitterArea);
                }
            }
        }
        // Continue along a cosine-distributed direction.
        const vec3 d = cosineDirection(n, uniform01(s), uniform01(s));
        diffuseSeen = true;
        ++rays;
        const auto hit = caster_.intersect(x, d, 0, 1e30, here);
        if (!hit) break;
        int next = hit->polygon;
        point3 y = x + hit->t * d;
        vec3 dir = d;
        if (isSpecular(specular_[size_t(next)])) {
            if (!specularAfterDiffuse) break;
            if (!throughSpecular(next, y, dir, throughput, total, s, rays)) break;
        } else if (glm::dot(polys_.polygons[size_t(next)].normal, d) >= 0) {
            break;
        }
        const double survive = std::min(1.0, std::max({throughput.r, throughput.g, throughput.b}));
        if (survive < 0.5) {
            if (uniform01(s) >= survive) break;
            throughput /= survive;
        }
        here = next;
        x = y;
        din = dir;
    }
    return total;
}

Rgb PathTracer::radiance(const point3& o, const vec3& d, std::uint64_t& s, int maxDepth,
                         double& rays, bool specularAfterDiffuse) const {
    ++rays;
    const auto hit = caster_.intersect(o, d, 0, 1e30);
    if (!hit) return {0, 0, 0};
    int p = hit->polygon;
    point3 x = o + hit->t * d;
    if (isSpecular(specular_[size_t(p)])) {
        // The eye sees through mirrors and glass: emitters met at the end of the chain are seen.
        Rgb total{0, 0, 0}, throughput{1, 1, 1};
        vec3 dir = d;
        if (!throughSpecular(p, x, dir, throughput, total, s, rays)) return total / pi;
        return (total +
                throughput * reflectedLight(p, x, dir, s, maxDepth, rays, specularAfterDiffuse)) /
               pi;
    }
    if (glm::dot(polys_.polygons[size_t(p)].normal, d) >= 0) return {0, 0, 0}; // a back face
    return (emission_[size_t(p)] +
            reflectedLight(p, x, d, s, maxDepth, rays, specularAfterDiffuse)) /
           pi;
}

PathTraceImage PathTracer::render(const Camera& camera, const PathTraceOptions& options,
                                  const std::function<void(double)>& progress) const {
    Stopwatch clock;
    PathTraceImage out;
    const int w = options.width, h = options.height;
    out.radiance = ImageF(w, h);
    out.surface.assign(size_t(w) * size_t(h), -1);
    const EyeRays eye(camera, w, h);
    std::atomic<int> rowsDone{0};
    const std::thread::id caller = std::this_thread::get_id();
    Stopwatch sinceReport;
    auto sample = [&](double px, double py, std::uint64_t& s, double& rays) {
        return radiance(camera.eye, eye.direction(px, py), s, options.maxDepth, rays,
                        options.specularAfterDiffuse);
    };
    auto afterRow = [&](int y) {
        for (int x = 0; x < w; ++x) {
            const auto centre =
                caster_.intersect(camera.eye, eye.direction(x + 0.5, y + 0.5), 0, 1e30);
            if (centre)
                out.surface[size_t(y) * size_t(w) + size_t(x)] =
                    polys_.surface[size_t(centre->polygon)];
        }
        const int done = rowsDone.fetch_add(1) + 1;
        if (progress && std::this_thread::get_id() == caller && sinceReport.seconds() > 0.25) {
            progress(double(done) / h);
            sinceReport = Stopwatch();
        }
    };
    out.raysCast = renderPixelRows(out.radiance, 0, h, options.samplesPerPixel, options.seed,
                                   sample, afterRow);
    out.seconds = clock.seconds();
    return out;
}

std::vector<int> cameraSurfaceIds(const Scene& scene, const Camera& camera, int w, int h,
                                  bool flatPieces) {
    const ScenePolygons polys = scenePolygons(scene);
    const RayCaster caster(polys.polygons);
    // The id of each polygon: its surface, or the first polygon of its surface in its plane
    std::vector<int> idOf(polys.polygons.size());
    const double tol = 1e-6 * scene.bounds().diagonal();
    for (size_t i = 0; i < idOf.size(); ++i) {
        idOf[i] = polys.surface[i];
        if (!flatPieces) continue;
        idOf[i] = int(i);
        const Polygon& p = polys.polygons[i];
        for (size_t j = 0; j < i; ++j) {
            const Polygon& q = polys.polygons[j];
            if (polys.surface[j] == polys.surface[i] && glm::dot(p.normal, q.normal) > 1 - 1e-6 &&
                std::abs(glm::dot(p.normal, q.vertices[0] - p.vertices[0])) < tol) {
                idOf[i] = idOf[j];
                break;
            }
        }
    }
    const EyeRays eye(camera, w, h);
    std::vector<int> ids(size_t(w) * size_t(h), -1);
    parallelFor(size_t(h), [&](size_t y) {
        for (int x = 0; x < w; ++x) {
            const auto hit =
                caster.intersect(camera.eye, eye.direction(x + 0.5, double(y) + 0.5), 0, 1e30);
            if (hit) ids[y * size_t(w) + size_t(x)] = idOf[size_t(hit->polygon)];
        }
    });
    return ids;
}

bool interiorPixel(const std::vector<int>& ids, const std::vector<int>* pieces, int w, int h, int x,
                   int y) {
    if (x < 1 || y < 1 || x + 1 >= w || y + 1 >= h) return false;
    const size_t at = size_t(y) * size_t(w) + size_t(x);
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const size_t n = size_t(y + dy) * size_t(w) + size_t(x + dx);
            if (ids[n] != ids[at] || (pieces && (*pieces)[n] != (*pieces)[at])) return false;
        }
    return true;
}

void surfacePixelMeans(const ImageF& image, const std::vector<int>& surface, int surfaces,
                       std::vector<Rgb>& means, std::vector<int>& counts,
                       const std::vector<int>* pieces) {
    means.assign(size_t(surfaces), Rgb(0));
    counts.assign(size_t(surfaces), 0);
    const int w = image.width, h = image.height;
    for (int y = 1; y + 1 < h; ++y)
        for (int x = 1; x + 1 < w; ++x) {
            const int s = surface[size_t(y) * size_t(w) + size_t(x)];
            if (s < 0 || s >= surfaces || !interiorPixel(surface, pieces, w, h, x, y)) continue;
            const float* p = image.at(x, y);
            means[size_t(s)] += Rgb(p[0], p[1], p[2]);
            ++counts[size_t(s)];
        }
    for (int s = 0; s < surfaces; ++s)
        if (counts[size_t(s)] > 0) means[size_t(s)] /= double(counts[size_t(s)]);
}

} // namespace rad
