// Step 13, the two-pass method: a radiosity pass solves the diffuse light (view-independent,
// once), then a ray tracer renders the view, adding what radiosity cannot model. At each diffuse
// point an eye ray meets, the radiance is the radiosity solution's B/pi interpolated as Gouraud
// display does (the vertex radiosities of core/mesh/vertex_radiosity.h, barycentric in the
// element met); mirrors reflect (Ks) and glass splits the ray into its reflected and refracted
// parts weighted by Fresnel's reflectance (total internal reflection included), to a depth
// limit, so the area lights are seen in mirrors and through glass. Anti-aliasing by stratified
// samples per pixel; rows are shared by the threads (core/base/parallel_for.h).
//
// Curved mirrors and glass reflect and refract about the shading normal interpolated from their
// polygons' vertex normals (Surface::normals; core/render/specular_bounce.h), with the flat
// polygon's normal for the side met and the offsets of new rays. Glossy materials (Ks with Ns)
// add to their diffuse part (read from the solution) a normalized Phong lobe sampled by
// importance: glossySamples directions where the eye meets it, one deeper in the tree.
//
// What it still misses: light that reaches a diffuse surface after a specular bounce (the
// caustic of the glass sphere on the floor, the light a mirror throws on the walls): the
// radiosity pass treats mirrors and glass as black occluders, and glossy surfaces as their
// diffuse part (docs/DESIGN.md §4), unless it is solved with extended form factors
// (core/render/specular_paths.h): the renderer reads whatever B it is given.
//
// The rays are cast by one RayCaster (Embree) built over the mesh's elements, so a hit names its
// element directly: no second lookup from the scene polygon to the element.
#pragma once

#include "core/display/camera.h"
#include "core/geometry/ray_caster.h"
#include "core/io/image.h"
#include "core/mesh/mesh.h"
#include "core/scene/scene.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace rad {

struct TwoPassOptions {
    int width = 640, height = 480;
    int samplesPerPixel = 4; // stratified over the pixel (rounded to a square)
    int maxDepth = 8;        // specular bounces along one branch of the ray tree
    std::uint64_t seed = 1;
    double minWeight = 1e-3; // a branch whose weight falls below this is not traced
    int glossySamples = 4;   // lobe directions at a glossy surface met by an eye ray (1 deeper)
    bool surfaceIds = true;  // render(): also the surface each pixel's centre ray meets (a ray
                             // per pixel more, for comparing images; the CLI needs none)
};

struct TwoPassImage {
    ImageF radiance;          // linear radiance, top row first (as the HDR images: B/pi)
    std::vector<int> surface; // per pixel: the surface the centre ray meets first, or -1 (empty
                              // without options.surfaceIds)
    double seconds = 0;
    double raysCast = 0;
};

// One segment of a pixel's ray tree, for drawing it (demo 13).
struct RaySegment {
    enum Kind { eye, reflected, refracted };
    Kind kind = eye;
    point3 from{0}, to{0};
    bool escaped = false; // met nothing: `to` is a point far along the ray
    bool diffuse = false; // ends at a diffuse front face: the radiance was read from the solution
    int element = -1;     // the element met, or -1
    double weight = 1;    // the product of Ks, Fresnel and Tf factors along the branch (max band)
    int depth = 0;
};

class TwoPassRenderer {
  public:
    // elementRadiosity: the solved B per element of `mesh` (which was meshed from `scene`).
    TwoPassRenderer(const Scene& scene, const Mesh& mesh,
                    const std::vector<Radiosity>& elementRadiosity);

    // The whole image; `progress` (may be empty) gets the fraction done, from the calling thread.
    TwoPassImage render(const Camera& camera, const TwoPassOptions& options,
                        const std::function<void(double)>& progress = {}) const;
    // Rows [rowBegin, rowEnd) of an image of options.width x options.height (a window that fills
    // its picture in slices between frames); returns the rays cast.
    double renderRows(const Camera& camera, const TwoPassOptions& options, ImageF& image,
                      int rowBegin, int rowEnd) const;
    // The radiosity-only view: the first surface met shows its Gouraud B/pi (mirrors and glass
    // show their diffuse part, black for pure ones), as step 8's display.
    ImageF radiosityView(const Camera& camera, int width, int height) const;

    // Radiance along o + t d (t > 0): the ray tree, to options' depth; `state` drives the glossy
    // lobes' samples (the first form seeds it from options.seed).
    Rgb radiance(const point3& o, const vec3& d, const TwoPassOptions& options, double& rays) const;
    Rgb radiance(const point3& o, const vec3& d, const TwoPassOptions& options, double& rays,
                 std::uint64_t& state) const;
    // The same tree as segments, for drawing.
    std::vector<RaySegment> rayTree(const point3& o, const vec3& d,
                                    const TwoPassOptions& options) const;
    // The eye ray through pixel (px, py) (continuous pixel coordinates, top row first).
    static vec3 pixelDirection(const Camera& camera, int width, int height, double px, double py);

    // B/pi of the solution at point x of element e (Gouraud: barycentric in the element).
    Rgb gouraudRadiance(int element, const point3& x) const;
    // The shading normal at point x of element e: interpolated from the vertex normals of the
    // scene polygon it was cut from, or the element's own normal on a facet.
    vec3 shadingNormal(int element, const point3& x) const;
    const RayCaster& caster() const { return caster_; }

  private:
    Rgb trace(const point3& o, const vec3& d, int ignore, int depth, double weight,
              const TwoPassOptions& options, double& rays, std::uint64_t& state,
              std::vector<RaySegment>* tree, RaySegment::Kind kind) const;
    // The glossy lobe's light at x (a glossy front face met along d): its samples, traced.
    Rgb glossyLight(const point3& x, const vec3& d, int element, int depth, double weight,
                    const TwoPassOptions& options, double& rays, std::uint64_t& state,
                    std::vector<RaySegment>* tree) const;

    const Scene& scene_;
    const Mesh& mesh_;
    std::vector<Radiosity> vertexB_;
    std::vector<Specular> specular_; // per element, from its surface's material
    std::vector<int> normalSource_; // per element: its surface's polygon with vertex normals, or -1
    RayCaster caster_;              // over the elements
    double far_ = 1;                // a length beyond the scene, for escaped segments
    double lift_ = 0;               // how far off a surface a bounced ray starts
};

} // namespace rad
