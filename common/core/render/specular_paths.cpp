#include "core/render/specular_paths.h"

#include "core/base/parallel_for.h"
#include "core/base/random.h"
#include "core/geometry/shading_normal.h"
#include "core/render/path_tracer.h"
#include "core/render/specular_bounce.h"

#include <algorithm>
#include <cmath>

namespace rad {

namespace {

std::vector<Polygon> outlines(const Mesh& mesh) {
    std::vector<Polygon> out(mesh.elements.size());
    for (size_t e = 0; e < out.size(); ++e) out[e] = mesh.elementPolygon(int(e));
    return out;
}

double meanBand(const Rgb& c) {
    return (c.r + c.g + c.b) / 3;
}

// A point uniform by area on a convex polygon: a triangle of its fan by area, then a point in it.
point3 uniformPoint(const Polygon& p, double u, double v, double w) {
    const auto& vs = p.vertices;
    std::vector<double> areas;
    double total = 0;
    for (size_t f = 1; f + 1 < vs.size(); ++f)
        total += areas.emplace_back(glm::length(glm::cross(vs[f] - vs[0], vs[f + 1] - vs[0])));
    double pick = u * total;
    size_t f = 0;
    while (f + 1 < areas.size() && pick >= areas[f]) pick -= areas[f++];
    const double r = std::sqrt(v);
    return (1 - r) * vs[0] + r * (1 - w) * vs[f + 1] + r * w * vs[f + 2];
}

} // namespace

SpecularPathRow::SpecularPathRow(const Scene& scene, const Mesh& mesh,
                                 std::unique_ptr<FormFactorRow> direct, SpecularPathOptions options)
    : scene_(scene), mesh_(mesh), direct_(std::move(direct)), options_(options),
      caster_(outlines(mesh)), lift_(1e-5 * scene.bounds().diagonal()) {}

void SpecularPathRow::computeRow(const Shooter& shooter, std::vector<double>& row) {
    direct_->computeRow(shooter, row);
    std::vector<double> extra;
    specularRow(shooter, extra);
    for (size_t j = 0; j < row.size() && j < extra.size(); ++j) row[j] += extra[j];
}

void SpecularPathRow::specularRow(const Shooter& shooter, std::vector<double>& row) {
    const size_t n = mesh_.elements.size();
    row.assign(n, 0.0);
    const std::uint64_t shot = shots_++;
    const double share = std::min(1.0, double(options_.fullShots) / double(shot + 1));
    const int rays = std::max(
        {1, std::min(options_.rays, options_.minRays), int(std::lround(options_.rays * share))});
    const Polygon& from = shooter.polygon;
    auto specularOf = [&](int e) -> const Specular& {
        return scene_.materialOf(scene_.surfaces[size_t(mesh_.elements[size_t(e)].surface)])
            .specular;
    };
    auto isSpecular = [&](int e) {
        const SpecularKind k = specularOf(e).kind;
        return k == SpecularKind::mirror || k == SpecularKind::glass;
    };
    auto shading = [&](int e, const point3& x) {
        const Element& el = mesh_.elements[size_t(e)];
        const Surface& s = scene_.surfaces[size_t(el.surface)];
        if (el.polygon < 0 || s.normalsOf(size_t(el.polygon)).empty()) return el.normal;
        const Polygon& p = s.polygons[size_t(el.polygon)];
        return interpolatedNormal(p.vertices, s.normalsOf(size_t(el.polygon)), el.normal, x);
    };
    // Chunks of rays, each with its own stream and its own deposits, summed in chunk order.
    constexpr int chunkRays = 256;
    const int chunks = (rays + chunkRays - 1) / chunkRays;
    std::vector<std::vector<std::pair<int, double>>> deposits(static_cast<size_t>(chunks));
    parallelFor(
        size_t(chunks),
        [&](size_t c) {
            std::uint64_t s = streamSeed(options_.seed, shot * std::uint64_t(chunks) + c);
            const int end = std::min(rays, int(c + 1) * chunkRays);
            for (int k = int(c) * chunkRays; k < end; ++k) {
                point3 x = uniformPoint(from, uniform01(s), uniform01(s), uniform01(s)) +
                           lift_ * from.normal;
                vec3 d = cosineDirection(from.normal, uniform01(s), uniform01(s));
                auto hit = caster_.intersect(x, d, 0, 1e30);
                if (!hit || !isSpecular(hit->polygon)) continue; // the direct row's light
                double w = 1;
                for (int bounce = 0; bounce < maxSpecularBounces && hit; ++bounce) {
                    const int e = hit->polygon;
                    const Element& el = mesh_.elements[size_t(e)];
                    x += hit->t * d;
                    if (!isSpecular(e)) {
                        if (glm::dot(el.normal, d) < 0) deposits[c].push_back({e, w});
                        break;
                    }
                    const Specular& sp = specularOf(e);
                    const vec3 ns = shading(e, x);
                    if (sp.kind == SpecularKind::mirror) {
                        if (glm::dot(el.normal, d) >= 0) break; // the back of a mirror
                        d = mirrorDirection(d, el.normal, ns);
                        w *= meanBand(sp.ks);
                    } else {
                        const GlassSplit g = glassSplit(d, el.normal, ns, sp.ior);
                        if (uniform01(s) < g.reflectance) {
                            d = g.reflected;
                        } else {
                            d = g.refracted;
                            if (g.entering) w *= meanBand(sp.tf);
                        }
                    }
                    const point3 o = x + (glm::dot(d, el.normal) > 0 ? lift_ : -lift_) * el.normal;
                    hit = caster_.intersect(o, d, 0, 1e30, e);
                    x = o;
                }
            }
        },
        1);
    for (const auto& list : deposits)
        for (const auto& [e, w] : list) row[size_t(e)] += w / rays;
    for (int e : shooter.skipReceivers)
        if (e >= 0 && size_t(e) < n) row[size_t(e)] = 0;
}

} // namespace rad
