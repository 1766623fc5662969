// An independent reference for whole-scene tests: a small Monte-Carlo path tracer that estimates
// the area-mean radiosity of each surface without meshes, form factors or hemicubes.
//   B(x) = E(x) + rho(x) H(x),   H(x) = integral of B(y) cos(theta_x) / pi over the hemisphere
// At each path vertex, light from emitters is sampled directly (a point on an emitter, weighted
// by the point-to-point kernel), and the path continues along a cosine-distributed direction;
// emitters hit by that continuation are not counted again. Russian roulette on the throughput
// keeps it unbiased. Only the front of a polygon emits and reflects (as in the radiosity model).
#pragma once

#include "core/scene/scene.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace radtest {

struct TracedPolygon {
    rad::Polygon poly;
    int surface;
    rad::Rgb rho, emission;
};

class PathTracer {
  public:
    explicit PathTracer(const rad::Scene& scene) {
        for (size_t s = 0; s < scene.surfaces.size(); ++s)
            for (auto& p : scene.surfaces[s].polygons) {
                const auto& m = scene.materialOf(scene.surfaces[s]);
                polys_.push_back({p, int(s), m.rho, m.emission});
                if (glm::length(m.emission) > 0)
                    emitters_.push_back(int(polys_.size()) - 1), emitterArea_ += p.area;
            }
        scale_ = scene.bounds().diagonal();
    }

    // Mean radiosity of surface s (W/m² per band) from n paths started uniformly on it, and the
    // standard error of that mean per band.
    void surfaceMean(int s, int n, std::uint64_t seed, rad::Rgb& mean, rad::Rgb& stdError) const {
        std::mt19937_64 rng(seed);
        std::vector<int> mine;
        double area = 0;
        for (size_t i = 0; i < polys_.size(); ++i)
            if (polys_[i].surface == s) mine.push_back(int(i)), area += polys_[i].poly.area;
        rad::Rgb sum{0, 0, 0}, sum2{0, 0, 0};
        for (int k = 0; k < n; ++k) {
            // A point uniform on the surface: a polygon by area, then a point in it.
            double pick = uniform(rng) * area;
            int pi = mine.back();
            for (int i : mine) {
                if (pick < polys_[size_t(i)].poly.area) {
                    pi = i;
                    break;
                }
                pick -= polys_[size_t(i)].poly.area;
            }
            rad::point3 x = pointIn(polys_[size_t(pi)].poly, rng);
            rad::Rgb b = polys_[size_t(pi)].emission + radiosityAfterEmission(pi, x, rng);
            sum += b;
            sum2 += b * b;
        }
        mean = sum / double(n);
        stdError = glm::sqrt(glm::max(sum2 / double(n) - mean * mean, rad::Rgb(0)) / double(n));
    }

  private:
    static double uniform(std::mt19937_64& rng) {
        return std::uniform_real_distribution<double>(0, 1)(rng);
    }

    static rad::point3 pointIn(const rad::Polygon& p, std::mt19937_64& rng) {
        const auto& v = p.vertices;
        double total = 0;
        for (size_t f = 1; f + 1 < v.size(); ++f)
            total += glm::length(glm::cross(v[f] - v[0], v[f + 1] - v[0]));
        double pick = uniform(rng) * total;
        size_t f = 1;
        for (; f + 2 < v.size(); ++f) {
            double a = glm::length(glm::cross(v[f] - v[0], v[f + 1] - v[0]));
            if (pick < a) break;
            pick -= a;
        }
        double r1 = std::sqrt(uniform(rng)), r2 = uniform(rng);
        return (1 - r1) * v[0] + r1 * (1 - r2) * v[f] + r1 * r2 * v[f + 1];
    }

    // The nearest polygon hit by the ray (origin o, unit direction d) beyond a small epsilon.
    int hit(const rad::point3& o, const rad::vec3& d, double maxT, double& tHit) const {
        int best = -1;
        tHit = maxT;
        for (size_t i = 0; i < polys_.size(); ++i) {
            const rad::Polygon& p = polys_[i].poly;
            double denom = glm::dot(p.normal, d);
            if (denom == 0) continue;
            double t = glm::dot(p.normal, p.vertices[0] - o) / denom;
            if (t <= 1e-7 * scale_ || t >= tHit) continue;
            rad::point3 q = o + t * d;
            bool inside = true;
            for (size_t k = 0; k < p.vertices.size() && inside; ++k) {
                const auto& a = p.vertices[k];
                const auto& b = p.vertices[(k + 1) % p.vertices.size()];
                inside = glm::dot(glm::cross(b - a, q - a), p.normal) >= 0;
            }
            if (inside) tHit = t, best = int(i);
        }
        return best;
    }

    // rho(x) H(x) at x on polygon pi: the light reflected there, its emission excluded.
    rad::Rgb radiosityAfterEmission(int pi, rad::point3 x, std::mt19937_64& rng) const {
        rad::Rgb total{0, 0, 0}, throughput{1, 1, 1};
        for (int depth = 0; depth < 1000; ++depth) {
            const TracedPolygon& here = polys_[size_t(pi)];
            rad::vec3 n = here.poly.normal;
            throughput *= here.rho;
            // Direct light: a point y on an emitter, uniform by area:
            // H_direct ~ E_y cos_x cos_y / (pi r²) * A_emitters, if y sees x.
            if (!emitters_.empty()) {
                double pick = uniform(rng) * emitterArea_;
                int ei = emitters_.back();
                for (int e : emitters_) {
                    if (pick < polys_[size_t(e)].poly.area) {
                        ei = e;
                        break;
                    }
                    pick -= polys_[size_t(e)].poly.area;
                }
                if (ei != pi) {
                    const TracedPolygon& light = polys_[size_t(ei)];
                    rad::point3 y = pointIn(light.poly, rng);
                    rad::vec3 d = y - x;
                    double r2 = glm::dot(d, d), r = std::sqrt(r2);
                    d /= r;
                    double cx = glm::dot(n, d), cy = -glm::dot(light.poly.normal, d);
                    double t;
                    if (cx > 0 && cy > 0 && hit(x, d, r * (1 - 1e-9), t) < 0)
                        total +=
                            throughput * light.emission * (cx * cy / (rad::pi * r2) * emitterArea_);
                }
            }
            // Continue along a cosine-distributed direction (pdf cos/pi: the estimator of H is
            // B(y)).
            double u1 = uniform(rng), u2 = uniform(rng);
            double sr = std::sqrt(u1), phi = 2 * rad::pi * u2;
            rad::vec3 t1 = std::abs(n.x) > 0.5 ? glm::normalize(glm::cross(n, rad::vec3(0, 1, 0)))
                                               : glm::normalize(glm::cross(n, rad::vec3(1, 0, 0)));
            rad::vec3 t2 = glm::cross(n, t1);
            rad::vec3 d = sr * std::cos(phi) * t1 + sr * std::sin(phi) * t2 + std::sqrt(1 - u1) * n;
            double t;
            int next = hit(x, d, 1e300, t);
            if (next < 0 || glm::dot(polys_[size_t(next)].poly.normal, d) >= 0)
                break; // escaped, or a back face
            // Russian roulette on the throughput.
            double survive = std::min(1.0, std::max({throughput.r, throughput.g, throughput.b}));
            if (survive < 0.5) {
                if (uniform(rng) >= survive) break;
                throughput /= survive;
            }
            pi = next;
            x = x + t * d;
        }
        return total;
    }

    std::vector<TracedPolygon> polys_;
    std::vector<int> emitters_;
    double emitterArea_ = 0, scale_ = 1;
};

} // namespace radtest
