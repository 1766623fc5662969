// The directions a ray takes at a mirror, at glass and at a glossy surface, shared by the two
// ray tracers (core/render/two_pass.h, core/render/path_tracer.h). Each surface point has two
// normals: the geometric one ng of its flat polygon, which says which side a ray comes from and
// which side a new ray must leave on, and the shading normal ns (core/geometry/shading_normal.h,
// equal to ng on a flat surface), which the smooth surface had there and which reflection and
// refraction turn about. Interpolated normals can lean so far that the mirror image of a ray about
// ns leaves below the polygon, or that ns itself points below it: then ng is used for that bounce
// (the direction is always on the right side and finite, never NaN).
//
// Glossy highlights (MTL Ks with Ns, illum 2): the normalized Phong lobe of Lafortune and
// Willems (1994), f = Ks (n + 2) / (2 pi) cos^n(alpha), alpha the angle between the outgoing
// direction and the mirror direction r of the incoming one about ns. It conserves energy: its
// albedo is Ks at normal incidence and less elsewhere (the lobe is cut by the horizon, and
// cos(theta) < cos(alpha) off the normal). It is sampled by importance, with density (n + 1) / (2
// pi) cos^n(alpha) about r, so that one sample's weight f cos(theta) / pdf is Ks (n + 2) / (n + 1)
// cos(theta), 0 below the surface.
#pragma once

#include "core/geometry/math.h"

namespace rad {

// ns turned to the side of the surface that unit d comes from, or ng turned so when ns leans to
// the other side of the polygon's plane.
vec3 facingShadingNormal(const vec3& d, const vec3& ng, const vec3& ns);

// The mirror direction of unit d about the shading normal; about ng when that would leave below
// the surface. Only for d meeting the front (dot(d, ng) < 0) or either side: it leaves on d's side.
vec3 mirrorDirection(const vec3& d, const vec3& ng, const vec3& ns);

// Glass of index `ior` (outside: vacuum) met by unit d: the side entered, Fresnel's reflectance
// and the two directions (refracted meaningless when reflectance is 1: total internal reflection).
struct GlassSplit {
    bool entering = true;    // d meets the front (dot(d, ng) < 0): into the glass
    double reflectance = 1;  // unpolarised Fresnel reflectance
    vec3 reflected{0, 0, 0}; // on d's side of the polygon
    vec3 refracted{0, 0, 0}; // on the other side
};
GlassSplit glassSplit(const vec3& d, const vec3& ng, const vec3& ns, double ior);

// A direction of the normalized Phong lobe about unit r, density (n + 1) / (2 pi) cos^n(alpha),
// from (u1, u2) in [0, 1)²: cos(alpha) = u1^(1 / (n + 1)).
vec3 phongLobeDirection(const vec3& r, double exponent, double u1, double u2);
// The weight f cos(theta) / pdf of a lobe direction w, per unit Ks: (n + 2) / (n + 1) cos(theta)
// about the facing shading normal nsf, 0 when w leaves below the facing geometric normal ngf.
double phongLobeWeight(const vec3& w, const vec3& ngf, const vec3& nsf, double exponent);
// The lobe's value per unit Ks, f / Ks = (n + 2) / (2 pi) cos^n(alpha), for w about r.
double phongLobeValue(const vec3& w, const vec3& r, double exponent);

} // namespace rad
