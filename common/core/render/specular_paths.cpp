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

// Points uniform by area on a convex polygon: a triangle of its fan by area, then a point in it.
class PolygonPoints {
  public:
    explicit PolygonPoints(const Polygon& p) : vertices_(p.vertices) {
        double total = 0;
        for (size_t f = 1; f + 1 < vertices_.size(); ++f)
            cumulative_.push_back(total +=
                                  glm::length(glm::cross(vertices_[f] - vertices_[0],
                                                         vertices_[f + 1] - vertices_[0])));
    }
    point3 operator()(double u, double v, double w) const {
        const double pick = u * cumulative_.back();
        size_t f = 0;
        while (f + 1 < cumulative_.size() && pick >= cumulative_[f]) ++f;
        const double r = std::sqrt(v);
        return (1 - r) * vertices_[0] + r * (1 - w) * vertices_[f + 1] + r * w * vertices_[f + 2];
    }

  private:
    std::vector<point3> vertices_;
    std::vector<double> cumulative_;
};

// Where a shot's rays start: uniform on the patch, or (when the solver says where the patch's
// unshot power is, Shooter::elementPower) on its elements in proportion to their power, uniform
// within each: a patch lit unevenly (the floor under the glass sphere, with its caustic) sends
// its light from where it is, as the progressive solver's shot, dB_p F_pj A_p = sum over the
// patch's elements e of dB_e F_ej A_e, says it should.
class ShotOrigins {
  public:
    ShotOrigins(const Shooter& shooter, const Mesh& mesh) {
        const size_t n = shooter.skipReceivers.size();
        if (shooter.elementPower.size() == n && n > 1) {
            double total = 0;
            for (size_t k = 0; k < n; ++k) {
                const int e = shooter.skipReceivers[k];
                const double p = shooter.elementPower[k];
                if (e < 0 || size_t(e) >= mesh.elements.size() || !(p > 0)) continue;
                sources_.emplace_back(mesh.elementPolygon(e));
                cdf_.push_back(total += p);
            }
        }
        if (sources_.empty()) sources_.emplace_back(shooter.polygon), cdf_.assign(1, 1.0);
    }
    point3 operator()(std::uint64_t& s) const {
        size_t k = 0;
        if (sources_.size() > 1) {
            const double pick = uniform01(s) * cdf_.back();
            k = std::min(size_t(std::upper_bound(cdf_.begin(), cdf_.end(), pick) - cdf_.begin()),
                         sources_.size() - 1);
        }
        return sources_[k](uniform01(s), uniform01(s), uniform01(s));
    }

  private:
    std::vector<PolygonPoints> sources_;
    std::vector<double> cdf_;
};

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
    const ShotOrigins origin(shooter, mesh_);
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
                point3 x = origin(s) + lift_ * from.normal;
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
    // The shooter's own elements are not skipped: a patch sends light to itself by way of a
    // mirror or through glass (the floor around a sphere resting on it, about 1% of the floor's
    // light in cornell-specular).
}

} // namespace rad
