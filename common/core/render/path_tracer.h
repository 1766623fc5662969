// The reference renderer: a Monte-Carlo path tracer that renders the scene from a camera with no
// mesh, no form factor and no hemicube, so that a radiosity image can be compared with an
// independent estimate of the same light. It solves the same physics as radiosity (diffuse
// surfaces, only the front of a polygon emits and reflects, back faces are black):
//   L(x) = E(x)/pi + rho(x)/pi * integral over the hemisphere of L(x, w) cos(theta) dw
// At each path vertex the light of the emitters is sampled directly (a point on an emitter by
// area, the point-to-point kernel cos_x cos_y / r²), the path continues along a cosine-
// distributed direction (the estimator of the integral is then rho times the radiance met), and
// emitters met by that continuation are not counted twice. Russian roulette ends paths without
// bias. Pixels are radiance (W/m²/sr per band), as the suite's HDR images (B/pi).
//
// Mirrors and glass (Material::specular, the reference of the two-pass method of step 13): a
// mirror reflects with its Ks; glass is a Fresnel dielectric of index Ni (the exact unpolarised
// Fresnel reflectance chooses reflection or refraction at random, total internal reflection
// included; Tf filters what enters). Direct-light rays are blocked by them, so light that reaches
// a diffuse point or the eye through a chain of specular bounces is counted when the chain meets
// an emitter: paths through glass onto the floor (caustics) are estimated, slowly but without
// bias. A scene without specular materials is traced exactly as before. Curved mirrors and glass
// turn rays about their interpolated shading normals (core/render/specular_bounce.h), as the
// two-pass renderer does. Glossy materials (Ks with Ns) are their diffuse part plus the
// normalized Phong lobe of specular_bounce.h, as in the two-pass renderer: at each glossy vertex
// the path takes the lobe or the diffuse part at random, in proportion to max Ks and max rho
// (and divides by that probability); a lobe direction is sampled by importance and the light it
// meets, emitters included, counts whole (no light sample for the lobe, so none counted twice).
// Restricted (specularAfterDiffuse false), a glossy vertex after a diffuse bounce is diffuse
// only, as the radiosity pass sees it.
#pragma once

#include "core/display/camera.h"
#include "core/geometry/ray_caster.h"
#include "core/io/image.h"
#include "core/scene/scene.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace rad {

// The longest chain of mirror and glass bounces followed before a path is dropped.
constexpr int maxSpecularBounces = 64;

// The unpolarised Fresnel reflectance of a dielectric interface, for the cosine of the incident
// angle (> 0) and eta = n_incident / n_transmitted; 1 past the critical angle.
double fresnelDielectric(double cosIn, double eta);
// The refracted direction of unit d through a surface of unit normal n facing it (dot(d, n) < 0),
// cosIn = -dot(d, n), eta as above; only below the critical angle.
vec3 refractDirection(const vec3& d, const vec3& n, double eta, double cosIn);

struct PathTraceOptions {
    int width = 320, height = 240;
    int samplesPerPixel = 64; // stratified over the pixel (rounded to a square)
    std::uint64_t seed = 1;
    int maxDepth = 1000; // bounces before a path stops (roulette ends most paths far earlier)
    // false: a path that leaves a diffuse point and meets a mirror or glass ends there (they are
    // black occluders to diffuse light, as in the radiosity pass), so only the paths the
    // two-pass method computes remain: eye, mirror and glass bounces, then diffuse ones. The
    // difference from true is the light delivered through specular bounces (caustics).
    bool specularAfterDiffuse = true;
};

struct PathTraceImage {
    ImageF radiance;          // linear, top row first
    std::vector<int> surface; // per pixel: the surface the centre ray meets, or -1
    double seconds = 0;
    double raysCast = 0;
};

class PathTracer {
  public:
    explicit PathTracer(const Scene& scene);

    // Renders the camera's view; `progress` (may be empty) gets the fraction done, from the
    // calling thread, a few times per second at most.
    PathTraceImage render(const Camera& camera, const PathTraceOptions& options,
                          const std::function<void(double)>& progress = {}) const;

    // Radiance reaching the eye along o + t d (t > 0), one sample; rng state in `state`.
    Rgb radiance(const point3& o, const vec3& d, std::uint64_t& state, int maxDepth, double& rays,
                 bool specularAfterDiffuse = true) const;

    const Scene& scene() const { return scene_; }

  private:
    // Follows mirror and glass from the hit `here` at x met along d, to the first diffuse front
    // face: updates here, x, d and throughput, adds the emission met after a specular bounce to
    // total; false when the path ends (escape, a back face, too many bounces).
    bool throughSpecular(int& here, point3& x, vec3& d, Rgb& throughput, Rgb& total,
                         std::uint64_t& state, double& rays) const;
    // The light reflected at the front of `here` at x, met along din (B units: pi x radiance).
    Rgb reflectedLight(int here, point3 x, vec3 din, std::uint64_t& state, int maxDepth,
                       double& rays, bool specularAfterDiffuse) const;

    const Scene& scene_;
    ScenePolygons polys_;
    RayCaster caster_;
    std::vector<Rgb> rho_, emission_;        // per polygon
    std::vector<Specular> specular_;         // per polygon
    std::vector<std::vector<vec3>> normals_; // per polygon: its vertex normals (empty: a facet)
    std::vector<int> emitters_;              // polygons that emit
    std::vector<double> emitterCdf_;         // cumulative area of emitters_
    double scale_ = 1;
};

// The surface the centre ray of each pixel meets (-1: none), for a w x h image of the camera:
// the same rays as render()'s surface ids, without the light (cheap, for comparing images).
// flatPieces: instead of the surface, the flat piece of it (its polygons in one plane share an
// id): the pixels where a surface folds, as a block's top meets its side, can then be told apart.
std::vector<int> cameraSurfaceIds(const Scene& scene, const Camera& camera, int width, int height,
                                  bool flatPieces = false);

// Whether pixel (x, y) of a w x h id image lies inside one region: it and its 8 neighbours carry
// the same id in `ids` and, when given, in `pieces` (not on a silhouette, a surface boundary or,
// with pieces, a fold). False on the image's border.
bool interiorPixel(const std::vector<int>& ids, const std::vector<int>* pieces, int w, int h, int x,
                   int y);

// The per-pixel mean over the interior pixels of each surface (interiorPixel, with `pieces` if
// given): what "the camera-seen mean radiance of a surface" means in the comparisons.
// counts[s] = pixels used.
void surfacePixelMeans(const ImageF& image, const std::vector<int>& surface, int surfaces,
                       std::vector<Rgb>& means, std::vector<int>& counts,
                       const std::vector<int>* pieces = nullptr);

} // namespace rad
