// Shading normals (core/geometry/shading_normal.h, core/render/specular_bounce.h) and the glossy
// lobe, on exact values:
//  - interpolation reproduces the vertex normals at the vertices and is continuous across a
//    quad's fan diagonal; a facet keeps its own normal;
//  - a shading normal that leans below the polygon (or a reflection that would leave below it)
//    gives finite directions on the right side of the polygon, never NaN;
//  - smoothness: a mirror sphere of 24 x 12 flat faces with `vn` reflects a smooth room within
//    2% (mean absolute difference inside its silhouette) of the exact sphere of the same radius,
//    which the test intersects itself; without the normals the facets are far off that; the
//    built-in glass sphere refracts as the exact one within 0.5 degrees;
//  - the normalized Phong lobe: its albedo is Ks at normal incidence (closed form) and at most
//    Ks at every angle (quadrature, independent of the sampler); the sampler's mean cos(alpha)
//    is (n + 1) / (n + 2) and its estimate of the albedo matches the quadrature;
//  - a glossy wall in a room of uniform radiance L seen head-on shows B/pi + Ks L;
//  - the path tracer draws the same lobe: a glossy floor under walls that only emit shows, at
//    0, 45 and 70 degrees, its diffuse part plus Ks times the lobe's albedo times their radiance.
#include "core/base/random.h"
#include "core/geometry/ray_caster.h"
#include "core/geometry/shading_normal.h"
#include "core/mesh/mesh.h"
#include "core/render/path_tracer.h"
#include "core/render/specular_bounce.h"
#include "core/render/two_pass.h"
#include "core/scene/builtin_scenes.h"
#include "core/scene/obj_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

using namespace rad;

TEST(ShadingNormal, InterpolatesTheVertexNormalsContinuously) {
    const std::vector<point3> quad = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    const std::vector<vec3> normals = {
        glm::normalize(vec3(-1, -1, 2)), glm::normalize(vec3(1, -1, 2)),
        glm::normalize(vec3(1, 1, 2)), glm::normalize(vec3(-1, 1, 2))};
    const vec3 ng(0, 0, 1);
    for (size_t k = 0; k < 4; ++k)
        EXPECT_NEAR(glm::length(interpolatedNormal(quad, normals, ng, quad[k]) - normals[k]), 0,
                    1e-12);
    // Across the diagonal (0, 2): both sides agree on it.
    for (double t : {0.1, 0.5, 0.9}) {
        const point3 on(t, t, 0);
        const vec3 below = interpolatedNormal(quad, normals, ng, on + vec3(1e-9, -1e-9, 0));
        const vec3 above = interpolatedNormal(quad, normals, ng, on + vec3(-1e-9, 1e-9, 0));
        EXPECT_NEAR(glm::length(below - above), 0, 1e-7);
    }
    // The centre of a symmetric fan: the normal of the plane; every result unit.
    EXPECT_NEAR(glm::length(interpolatedNormal(quad, normals, ng, {0.5, 0.5, 0}) - ng), 0, 1e-12);
    EXPECT_EQ(interpolatedNormal(quad, {}, ng, {0.3, 0.2, 0}), ng); // a facet
    // Opposed normals cancelling at the midpoint: the geometric normal, not NaN.
    const std::vector<point3> tri = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    const std::vector<vec3> opposed = {{1, 0, 0}, {-1, 0, 0}, {0, 0, 1}};
    EXPECT_EQ(interpolatedNormal(tri, opposed, ng, {0.5, 0, 0}), ng);
}

TEST(ShadingNormal, NormalsBelowTheSurfaceGiveFiniteDirectionsOnTheRightSide) {
    const vec3 ng(0, 0, 1);
    // Shading normals leaning 0, 60, 89, 100 and 180 degrees from ng, rays from grazing to steep.
    for (double lean : {0.0, 60.0, 89.0, 100.0, 180.0})
        for (double in : {1.0, 30.0, 60.0, 89.9}) {
            const double a = lean * pi / 180, b = in * pi / 180;
            const vec3 ns(std::sin(a), 0, std::cos(a));
            for (double side : {1.0, -1.0}) {
                // From the front (side 1) or from behind (side -1), leaning away from ns.
                const vec3 d(std::sin(b), 0, -side * std::cos(b));
                const vec3 r = mirrorDirection(d, ng, ns);
                ASSERT_TRUE(isFinite(r)) << lean << " " << in;
                EXPECT_GT(side * glm::dot(r, ng), 0) << "a reflection below the surface";
                EXPECT_NEAR(glm::length(r), 1, 1e-12);
                const GlassSplit g = glassSplit(d, ng, ns, 1.5);
                EXPECT_EQ(g.entering, side > 0);
                ASSERT_TRUE(isFinite(g.reflected) && std::isfinite(g.reflectance));
                EXPECT_GT(side * glm::dot(g.reflected, ng), 0);
                EXPECT_GE(g.reflectance, 0);
                EXPECT_LE(g.reflectance, 1);
                if (g.reflectance < 1) {
                    ASSERT_TRUE(isFinite(g.refracted));
                    EXPECT_LT(side * glm::dot(g.refracted, ng), 0) << "refracted back out";
                }
            }
        }
    // ns = ng: the plain mirror and Snell's law.
    const vec3 d = glm::normalize(vec3(1, 0, -1));
    EXPECT_NEAR(glm::length(mirrorDirection(d, ng, ng) - glm::normalize(vec3(1, 0, 1))), 0, 1e-12);
}

namespace {

// The OBJ text of a room (a cube of side 8 about the origin, faces inward, walls "room") with a
// mirror sphere of radius 1 at the origin: `segments` x `segments / 2` faces, vertices on the
// exact sphere, with their exact normals as vn when `normals`.
std::string mirrorSphereObj(int segments, bool normals) {
    std::ostringstream o;
    o.precision(17);
    o << "mtllib sphere.mtl\n";
    const double h = 4;
    const double c[8][3] = {{-h, -h, -h}, {h, -h, -h}, {h, h, -h}, {-h, h, -h},
                            {-h, -h, h},  {h, -h, h},  {h, h, h},  {-h, h, h}};
    for (auto& v : c) o << "v " << v[0] << " " << v[1] << " " << v[2] << "\n";
    o << "o room\nusemtl wall\n"
      << "f 1 2 3 4\nf 5 8 7 6\nf 1 5 6 2\nf 4 3 7 8\nf 1 4 8 5\nf 2 6 7 3\n";
    const int rings = segments / 2;
    auto index = [&](int ring, int seg) { // vertex number (1-based) of (ring, seg)
        if (ring == 0) return 9;
        if (ring == rings) return 10;
        return 11 + (ring - 1) * segments + seg % segments;
    };
    auto put = [&](double x, double y, double z) {
        o << "v " << x << " " << y << " " << z << "\n";
        if (normals) o << "vn " << x << " " << y << " " << z << "\n";
    };
    put(0, 1, 0);
    put(0, -1, 0);
    for (int r = 1; r < rings; ++r)
        for (int k = 0; k < segments; ++k) {
            const double theta = pi * r / rings, phi = 2 * pi * k / segments;
            put(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
        }
    o << "o sphere\nusemtl mirror\n";
    auto position = [&](int ring, int seg) {
        const double theta = pi * ring / rings, phi = 2 * pi * seg / segments;
        return vec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                    -std::sin(theta) * std::sin(phi));
    };
    for (int r = 0; r < rings; ++r)
        for (int k = 0; k < segments; ++k) {
            std::vector<std::pair<int, int>> loop =
                r == 0           ? std::vector<std::pair<int, int>>{{0, 0}, {1, k}, {1, k + 1}}
                : r == rings - 1 ? std::vector<std::pair<int, int>>{{r, k}, {rings, 0}, {r, k + 1}}
                                 : std::vector<std::pair<int, int>>{
                                       {r, k}, {r + 1, k}, {r + 1, k + 1}, {r, k + 1}};
            // Counter-clockwise seen from outside: the front faces away from the centre.
            const vec3 p0 = position(loop[0].first, loop[0].second);
            const vec3 p1 = position(loop[1].first, loop[1].second);
            const vec3 p2 = position(loop[2].first, loop[2].second);
            if (glm::dot(glm::cross(p1 - p0, p2 - p0), p0 + p1 + p2) < 0)
                std::reverse(loop.begin(), loop.end());
            o << "f";
            for (auto [ring, seg] : loop) {
                const int v = index(ring, seg);
                // Normals were written beside their vertices: the n-th vn is the (n + 8)-th v.
                o << " " << v;
                if (normals) o << "//" << v - 8;
            }
            o << "\n";
        }
    return o.str();
}

const char* sphereMtl = "newmtl wall\nKd 0.5 0.5 0.5\nKe 1 1 1\n"
                        "newmtl mirror\nKd 0 0 0\nKs 1 1 1\nillum 3\n";

// A smooth, varied radiosity over the walls (the mirror has none).
Radiosity wallRadiosity(const point3& x) {
    return Rgb(1 + 0.5 * std::sin(0.6 * x.x + 0.3 * x.y), 1 + 0.5 * std::cos(0.5 * x.z - 0.4 * x.y),
               1 + 0.4 * std::sin(0.45 * (x.x + x.y + x.z)));
}

struct SphereImages {
    double meanAbsolute = 0; // mean |two-pass - exact| over the sphere's interior pixels
    double meanExact = 0;
    int pixels = 0;
};

// The two-pass renderer's image of the faceted sphere against the exact sphere's, traced by the
// test: the eye ray meets the sphere |o + t d| = 1 exactly, reflects about the exact normal, and
// the reflected ray reads the same room (its walls only, by a caster of their own) through the
// renderer's Gouraud radiance.
SphereImages compareWithExactSphere(bool normals) {
    const Scene scene = loadObjText(mirrorSphereObj(24, normals), "sphere.obj", sphereMtl, true);
    const Mesh mesh = meshScene(scene, {1.0, 0.5});
    std::vector<Radiosity> B;
    std::vector<Polygon> wallPolys;
    std::vector<int> wallElement;
    for (size_t e = 0; e < mesh.elements.size(); ++e) {
        const bool wall = scene.surfaces[size_t(mesh.elements[e].surface)].name == "room";
        B.push_back(wall ? wallRadiosity(mesh.elements[e].centre) : Rgb(0));
        if (wall) wallPolys.push_back(mesh.elementPolygon(int(e))), wallElement.push_back(int(e));
    }
    const TwoPassRenderer renderer(scene, mesh, B);
    const RayCaster walls(wallPolys);
    Camera cam;
    cam.eye = {0.4, 0.7, 3.0};
    cam.target = {0, 0, 0};
    cam.up = {0, 1, 0};
    cam.fovYDegrees = 45;
    const int w = 120, h = 120;
    TwoPassOptions o;
    o.maxDepth = 2;
    SphereImages out;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const vec3 d =
                glm::normalize(TwoPassRenderer::pixelDirection(cam, w, h, x + 0.5, y + 0.5));
            // The exact sphere: t² + 2 (o.d) t + |o|² - 1 = 0. Inside its silhouette: the ray
            // passes the centre at under 0.9 of the radius (the facets, inscribed, fill that).
            const double b = glm::dot(cam.eye, d), c = glm::dot(cam.eye, cam.eye) - 1;
            const double miss2 = c + 1 - b * b; // squared distance of the ray from the centre
            if (miss2 > 0.9 * 0.9) continue;
            const double t = -b - std::sqrt(b * b - c);
            const point3 p = cam.eye + t * d;
            const vec3 n = glm::normalize(p);
            const vec3 r = d - 2 * glm::dot(d, n) * n;
            const auto hit = walls.intersect(p, r, 0, 1e30);
            if (!hit) continue;
            const Rgb exact =
                renderer.gouraudRadiance(wallElement[size_t(hit->polygon)], p + hit->t * r);
            double rays = 0;
            const Rgb traced = renderer.radiance(cam.eye, d, o, rays);
            out.meanAbsolute += glm::dot(glm::abs(traced - exact), Rgb(1.0 / 3));
            out.meanExact += glm::dot(exact, Rgb(1.0 / 3));
            ++out.pixels;
        }
    out.meanAbsolute /= out.pixels, out.meanExact /= out.pixels;
    return out;
}

} // namespace

TEST(ShadingNormal, A24SegmentSphereWithNormalsReflectsAsTheExactSphere) {
    const SphereImages smooth = compareWithExactSphere(true);
    const SphereImages facets = compareWithExactSphere(false);
    // The sphere fills a disc of radius about 0.34 of the image's half height: thousands of
    // pixels, each compared.
    ASSERT_GT(smooth.pixels, 2000);
    const double smoothError = smooth.meanAbsolute / smooth.meanExact;
    const double facetError = facets.meanAbsolute / facets.meanExact;
    // The goal: within 2%. What remains is the facets' positions (up to 1.7% of the
    // radius inside: cos(7.5 degrees)) and the normal interpolated linearly over 15 degrees.
    EXPECT_LT(smoothError, 0.02) << "facets: " << facetError;
    // The same sphere as facets reflects a mosaic: the test sees the difference.
    EXPECT_GT(facetError, 2 * smoothError);
    RecordProperty("smooth", std::to_string(smoothError));
    RecordProperty("facets", std::to_string(facetError));
    std::printf("mirror sphere vs exact: smooth %.4f, facets %.4f\n", smoothError, facetError);
}

namespace {

// The albedo of the lobe per unit Ks for incidence `theta` (radians from the normal z), by
// quadrature over the directions about the mirror direction (midpoint rule in alpha and phi).
double lobeAlbedo(double exponent, double theta) {
    const vec3 n(0, 0, 1), r(std::sin(theta), 0, std::cos(theta));
    const ShadingBasis basis = shadingBasis(r);
    const int na = 1500, nphi = 360;
    double sum = 0;
    for (int i = 0; i < na; ++i) {
        const double alpha = (i + 0.5) / na * (pi / 2), da = pi / 2 / na;
        for (int j = 0; j < nphi; ++j) {
            const double phi = (j + 0.5) / nphi * 2 * pi, dphi = 2 * pi / nphi;
            const vec3 w = std::sin(alpha) * (std::cos(phi) * basis.t1 + std::sin(phi) * basis.t2) +
                           std::cos(alpha) * r;
            const double cosTheta = glm::dot(w, n);
            if (cosTheta <= 0) continue;
            sum += phongLobeValue(w, r, exponent) * cosTheta * std::sin(alpha) * da * dphi;
        }
    }
    return sum;
}

} // namespace

TEST(GlossyLobe, AlbedoIsKsAtNormalIncidenceAndNeverMore) {
    for (double n : {1.0, 10.0, 100.0}) {
        // Closed form at normal incidence: (n + 2) / (2 pi) * 2 pi * integral of cos^(n+1) = 1.
        EXPECT_NEAR(lobeAlbedo(n, 0), 1, 1e-4) << n;
        double previous = 1 + 1e-4;
        for (double deg : {20.0, 45.0, 70.0, 85.0}) {
            const double a = lobeAlbedo(n, deg * pi / 180);
            EXPECT_LE(a, 1.0) << n << " " << deg;
            EXPECT_LE(a, previous) << "the albedo falls towards grazing";
            previous = a;
        }
    }
}

TEST(GlossyLobe, SamplerMatchesItsDensityAndTheAlbedo) {
    const vec3 ng(0, 0, 1);
    std::uint64_t state = 7;
    for (double n : {1.0, 10.0, 100.0})
        for (double deg : {0.0, 45.0, 70.0}) {
            const double theta = deg * pi / 180;
            const vec3 d(std::sin(theta), 0, -std::cos(theta));
            const vec3 r = mirrorDirection(d, ng, ng);
            const int count = 200000;
            double cosAlpha = 0, cos2 = 0, weight = 0, weight2 = 0;
            for (int k = 0; k < count; ++k) {
                const vec3 w = phongLobeDirection(r, n, uniform01(state), uniform01(state));
                const double c = glm::dot(w, r), f = phongLobeWeight(w, ng, ng, n);
                cosAlpha += c, cos2 += c * c, weight += f, weight2 += f * f;
            }
            cosAlpha /= count, weight /= count;
            // 5 standard errors of each mean.
            const double seC = std::sqrt((cos2 / count - cosAlpha * cosAlpha) / count);
            const double seW = std::sqrt((weight2 / count - weight * weight) / count);
            EXPECT_NEAR(cosAlpha, (n + 1) / (n + 2), 5 * seC + 1e-9) << n << " " << deg;
            EXPECT_NEAR(weight, lobeAlbedo(n, theta), 5 * seW + 1e-4) << n << " " << deg;
        }
}

TEST(GlossyLobe, AGlossyWallInAUniformRoomAddsKsTimesTheRadiance) {
    // The unit cube, faces inward; the floor y = 0 glossy (Kd 0.3, Ks 0.5, Ns 20). Every other
    // element carries B = 2 (radiance 2/pi everywhere), the floor B = 1.
    const std::string obj = "mtllib g.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                            "v 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                            "o floor\nusemtl glossy\nf 1 5 6 2\n"
                            "o walls\nusemtl wall\nf 1 2 3 4\nf 5 8 7 6\nf 4 3 7 8\nf 1 4 8 5\n"
                            "f 2 6 7 3\n";
    const std::string mtl = "newmtl glossy\nKd 0.3 0.3 0.3\nKs 0.5 0.5 0.5\nNs 20\nillum 2\n"
                            "newmtl wall\nKd 0.5 0.5 0.5\nKe 1 1 1\n";
    const Scene scene = loadObjText(obj, "g.obj", mtl, true);
    ASSERT_EQ(scene.materialOf(scene.surfaces[0]).specular.kind, SpecularKind::glossy);
    const Mesh mesh = meshScene(scene, {0.5, 0.25});
    std::vector<Radiosity> B;
    for (const Element& e : mesh.elements) B.push_back(Rgb(e.surface == 0 ? 1.0 : 2.0));
    const TwoPassRenderer renderer(scene, mesh, B);
    TwoPassOptions o;
    o.glossySamples = 4;
    // Straight down onto the floor: the albedo at normal incidence is exactly Ks.
    const double expected = 1 / pi + 0.5 * 2 / pi;
    double sum = 0, rays = 0;
    std::uint64_t state = 3;
    const int count = 5000;
    for (int k = 0; k < count; ++k)
        sum += renderer.radiance({0.5, 0.9, 0.5}, {0, -1, 0}, o, rays, state).g;
    // One sample's lobe weight (n + 2)/(n + 1) cos(theta) has a spread of about 0.04 at Ns 20:
    // the mean of 20 000 is within 1e-3 of its expectation; 0.5%.
    EXPECT_NEAR(sum / count, expected, 0.005 * expected);
    // Without the lobe the wall would show its diffuse part only.
    EXPECT_GT(sum / count, 1.4 / pi);
}

// The path tracer draws a glossy surface with the same lobe (the reference stays a reference): a
// glossy floor (Kd 0.3, Ks 0.5, Ns 20) in a unit cube whose other faces only emit (E = 2, rho =
// 0: radiance 2/pi everywhere, exactly) is seen, along a direction at theta from its normal, at
// rho 2/pi + Ks albedo(theta) 2/pi: the diffuse part sees the walls' irradiance 2, the lobe their
// radiance. Head-on the albedo is 1 (closed form); at 45 and 70 degrees, the quadrature above.
TEST(GlossyLobe, ThePathTracerSeesAGlossyFloorAsTheClosedForm) {
    Scene scene;
    const int wall = scene.addMaterial({"wall", Rgb(0), Rgb(2)});
    Material glossy{"glossy", Rgb(0.3), Rgb(0)};
    glossy.specular.kind = SpecularKind::glossy;
    glossy.specular.ks = Rgb(0.5);
    glossy.specular.ns = 20;
    const int floor = scene.addMaterial(glossy);
    const point3 c[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                         {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    const int faces[6][4] = {{0, 1, 2, 3}, {4, 7, 6, 5}, {0, 4, 5, 1},
                             {3, 2, 6, 7}, {0, 3, 7, 4}, {1, 5, 6, 2}};
    for (int f = 0; f < 6; ++f) {
        std::vector<point3> loop;
        for (int k = 0; k < 4; ++k) loop.push_back(c[faces[f][k]]);
        scene.addSurface("face" + std::to_string(f), f == 0 ? floor : wall, {loop});
    }
    ASSERT_GT(scene.surfaces[0].polygons[0].normal.z, 0.5); // the floor z = 0 faces the room
    const PathTracer tracer(scene);
    for (double deg : {0.0, 45.0, 70.0}) {
        const double theta = deg * pi / 180;
        const vec3 d(std::sin(theta), 0, -std::cos(theta));
        const point3 o = point3(0.5, 0.5, 0) - 0.4 * d; // meets the floor at its centre
        const double expected = (0.3 * 2 + 0.5 * lobeAlbedo(20, theta) * 2) / pi;
        std::uint64_t state = 11;
        const int count = 40000;
        double sum = 0, sq = 0, rays = 0;
        for (int k = 0; k < count; ++k) {
            const double v = tracer.radiance(o, d, state, 1000, rays).g;
            sum += v, sq += v * v;
        }
        const double mean = sum / count, se = std::sqrt((sq / count - mean * mean) / count);
        EXPECT_NEAR(mean, expected, 4 * se) << deg << " degrees";
        // Drawn by its diffuse part only, it would show 0.6/pi: the lobe adds Ks albedo 2/pi.
        EXPECT_GT(mean, 0.6 / pi + 0.5 * (0.5 * lobeAlbedo(20, theta) * 2 / pi)) << deg;
    }
}

// The built-in glass sphere (64 x 32 faces with their exact normals) refracts as the exact sphere
// of its radius: the rays inside and after it, from the two-pass renderer's ray tree, within 0.5
// degrees of Snell's law applied at the exact sphere, which the test intersects itself.
TEST(ShadingNormal, TheGlassSphereRefractsAsTheExactSphere) {
    const Scene scene = cornellSpecular();
    const Mesh mesh = meshScene(scene, {200, 100});
    const TwoPassRenderer renderer(scene, mesh, std::vector<Radiosity>(mesh.elements.size()));
    const point3 c(170, 100, 170);
    const double radius = 100, ior = 1.5;
    TwoPassOptions o;
    o.minWeight = 0;
    o.maxDepth = 2;
    const point3 eye(278, 273, -800);
    double worst = 0; // degrees
    for (const vec3 aim : {vec3(0, 30, 0), vec3(40, -20, 0), vec3(-70, 10, 0), vec3(0, 0, 0),
                           vec3(55, 55, 0), vec3(-20, -80, 0), vec3(85, -5, 0)}) {
        const vec3 d = glm::normalize(c + aim - eye);
        // The exact sphere: entry, refraction, exit, refraction.
        auto far = [&](const point3& p, const vec3& v, bool second) {
            const vec3 oc = p - c;
            const double b = glm::dot(oc, v), q = glm::dot(oc, oc) - radius * radius;
            return second ? -b + std::sqrt(b * b - q) : -b - std::sqrt(b * b - q);
        };
        const point3 p1 = eye + far(eye, d, false) * d;
        const vec3 n1 = glm::normalize(p1 - c);
        const vec3 t1 = refractDirection(d, n1, 1 / ior, -glm::dot(d, n1));
        const point3 p2 = p1 + far(p1, t1, true) * t1;
        const vec3 n2 = -glm::normalize(p2 - c);
        const double cos2 = -glm::dot(t1, n2);
        ASSERT_LT(fresnelDielectric(cos2, ior), 1); // the exact sphere never traps light
        const vec3 t2 = refractDirection(t1, n2, ior, cos2);
        const std::vector<RaySegment> tree = renderer.rayTree(eye, d, o);
        const RaySegment *inside = nullptr, *out = nullptr;
        for (const RaySegment& s : tree) {
            if (s.kind != RaySegment::refracted) continue;
            if (s.depth == 1) inside = &s;
            if (s.depth == 2) out = &s;
        }
        ASSERT_TRUE(inside && out);
        const auto degrees = [](const vec3& a, const vec3& b) {
            return std::acos(
                       std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) *
                   180 / pi;
        };
        worst = std::max(
            {worst, degrees(inside->to - inside->from, t1), degrees(out->to - out->from, t2)});
        EXPECT_LT(glm::length(inside->from - p1), 1.0); // mm: the facets lie within 0.12 mm
    }
    std::printf("glass sphere vs exact: worst direction %.3f degrees\n", worst);
    // Measured 0.19 degrees (the hit on a facet, up to 0.12 mm inside the sphere, and the normal
    // interpolated linearly over 5.6 degrees); the facets' own normals miss by 1.6 degrees.
    EXPECT_LT(worst, 0.5);
}
