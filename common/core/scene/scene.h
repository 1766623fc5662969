// The scene: named surfaces, each a list of convex planar polygons with one material.
// Units (docs/DESIGN.md §4): reflectance rho is a fraction in [0,1) per band, emission E is the
// emitted radiosity (exitance) in W/m² per band. A camera sees radiance B/pi.
#pragma once

#include "core/display/camera.h"
#include "core/geometry/polygon.h"

#include <optional>
#include <string>
#include <vector>

namespace rad {

// The largest emitted radiosity E per band, W/m²: 16 times the sun's surface (6.3e7 W/m²).
// With coordinates below 1e9 units and rho below 1 every derived quantity (power, B, B/pi)
// stays finite in double, and B in the single precision of PLY, PFM and GL.
constexpr double maxEmission = 1e9;

// What a ray tracer adds to a material (MTL Ks, Ns, Ni, d/Tr, Tf, illum). The radiosity solve
// sees only the diffuse part (rho, emission): a pure mirror or glass has rho = 0 there and only
// occludes (docs/DESIGN.md §4). The defaults make a material purely diffuse.
enum class SpecularKind { none, glossy, mirror, glass };

struct Specular {
    SpecularKind kind = SpecularKind::none;
    Rgb ks{0, 0, 0};     // specular reflectance (the mirror's colour, a highlight's weight)
    double ns = 0;       // Phong exponent of a glossy highlight
    double ior = 1;      // Ni: index of refraction of glass (>= 1, the outside is vacuum)
    Rgb tf{1, 1, 1};     // Tf: the colour glass lets through, each band in [0, 1]
    double dissolve = 1; // d (or 1 - Tr): kept as read; the renderers do not use it
    int illum = -1;      // the MTL illumination model as read (-1: none given)
};

struct Material {
    std::string name;
    Rgb rho{0.5, 0.5, 0.5}; // diffuse reflectance, each band in [0,1)
    Rgb emission{0, 0, 0};  // emitted radiosity E, W/m², each band in [0, maxEmission]
    Specular specular{};    // none: purely diffuse
};

struct Surface {
    std::string name;              // from the OBJ object/group, or the built-in scene's table
    int material = 0;              // index into Scene::materials
    std::vector<Polygon> polygons; // convex and planar, each with its derived normal and area
    // Shading normals (core/geometry/shading_normal.h): per polygon, a unit normal per vertex, or
    // none (the polygon is a facet: its own normal). Shorter than `polygons` or empty: the rest
    // are facets. Only the ray tracers' mirrors, glass and glossy highlights read them.
    std::vector<std::vector<vec3>> normals;

    double area() const;
    // Polygon p's vertex normals; empty for a facet.
    const std::vector<vec3>& normalsOf(size_t p) const;
};

struct Scene {
    std::string name;
    std::vector<Material> materials;
    std::vector<Surface> surfaces;
    double metresPerUnit = 1;     // scene units to metres (the Cornell box is in mm: 0.001)
    std::optional<Camera> camera; // a published or chosen camera; else fitCamera(bounds())
    std::vector<std::string> warnings;

    const Material& materialOf(const Surface& s) const { return materials[size_t(s.material)]; }
    Bounds bounds() const;
    Camera viewCamera() const { return camera ? *camera : fitCamera(bounds()); }
    size_t polygonCount() const;
    Rgb emittedPower() const; // sum of E·A in watts per band (areas converted to m²)
    double totalArea() const;

    // Adds a surface from raw vertex loops (any simple polygons): computes normals and areas,
    // splits non-planar or concave loops into triangles, drops zero-area loops.
    // Returns the number of loops dropped as degenerate.
    int addSurface(const std::string& surfaceName, int material,
                   const std::vector<std::vector<point3>>& loops);
    // The same with a unit shading normal at each loop vertex (loopNormals[i] the size of
    // loops[i], or empty: a facet); the pieces of a split loop keep their vertices' normals.
    int addSurface(const std::string& surfaceName, int material,
                   const std::vector<std::vector<point3>>& loops,
                   const std::vector<std::vector<vec3>>& loopNormals);
    int addMaterial(const Material& m);

    // Throws InputError when a material breaks the units' rules (rho outside [0,1), E < 0,
    // non-finite), a shading normal is not a finite unit vector (one per vertex), or the scene
    // has no surface.
    void validate() const;
};

} // namespace rad
