// The specular part of the reference path tracer and the ray tracer of the two-pass method
// (core/render/path_tracer.h, core/render/two_pass.h), on exact values:
//  - Fresnel's reflectance at normal incidence ((n-1)/(n+1))², 1 past the critical angle, and
//    Snell's law for the refracted direction;
//  - the furnace with a mirror and glass: a closed cube whose diffuse faces all emit E and
//    reflect rho is filled with the uniform radiance L = E / (pi (1 - rho)). A lossless mirror
//    (Ks = 1) reflects L into L, and clear glass (Tf = 1) carries L through unchanged (Fresnel's
//    split conserves energy, the n² radiance law cancels on the way out), so every pixel still
//    sees L, through the mirror and the glass as well. A lost or double-counted branch, a wrong
//    Fresnel weight or a wrong refraction moves the image off that value;
//  - the built-in cornell-specular scene: closed spheres with outward normals, in the box;
//  - what a window shows (core/render/two_pass_picture.h): the picture filled in slices is the
//    whole image, and starts over when the camera moves; a clicked pixel's ray tree says when a
//    reflection leaves the room towards the eye.
#include "core/geometry/ray_caster.h"
#include "core/mesh/mesh.h"
#include "core/render/path_tracer.h"
#include "core/render/specular_bounce.h"
#include "core/render/two_pass.h"
#include "core/render/two_pass_picture.h"
#include "core/scene/builtin_scenes.h"

#include <gtest/gtest.h>

#include <map>

using namespace rad;

namespace {

const double rhoGlow = 0.5, eGlow = 2.0;

// The unit cube, faces inward; the face z = 0 a perfect mirror; a glass cube in the middle.
Scene specularFurnace() {
    Scene s;
    const int glow = s.addMaterial({"glow", Rgb(rhoGlow), Rgb(eGlow)});
    Material mirror{"mirror", Rgb(0), Rgb(0)};
    mirror.specular.kind = SpecularKind::mirror;
    mirror.specular.ks = Rgb(1);
    const int m = s.addMaterial(mirror);
    Material glass{"glass", Rgb(0), Rgb(0)};
    glass.specular.kind = SpecularKind::glass;
    glass.specular.ior = 1.5;
    const int g = s.addMaterial(glass);
    const point3 c[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                         {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    const int faces[6][4] = {{0, 1, 2, 3}, {4, 7, 6, 5}, {0, 4, 5, 1},
                             {3, 2, 6, 7}, {0, 3, 7, 4}, {1, 5, 6, 2}};
    for (int f = 0; f < 6; ++f) {
        std::vector<point3> loop, inner;
        for (int k = 0; k < 4; ++k) loop.push_back(c[faces[f][k]]);
        // The glass cube: the same faces shrunk about the centre, reversed to face outward,
        // and turned a little so that no face is square to the eye.
        for (int k = 3; k >= 0; --k) {
            const vec3 p = 0.3 * (c[faces[f][k]] - vec3(0.5));
            const double a = 0.4;
            inner.push_back(vec3(0.5) + vec3(std::cos(a) * p.x + std::sin(a) * p.z, p.y,
                                             -std::sin(a) * p.x + std::cos(a) * p.z));
        }
        s.addSurface("face" + std::to_string(f), f == 0 ? m : glow, {loop});
        s.addSurface("glass" + std::to_string(f), g, {inner});
    }
    return s;
}

Camera furnaceCamera() {
    Camera cam;
    cam.eye = {0.5, 0.55, 0.95};
    cam.target = {0.45, 0.5, 0};
    cam.fovYDegrees = 90;
    return cam;
}

} // namespace

TEST(Fresnel, NormalIncidenceCriticalAngleAndSnell) {
    // Normal incidence: ((n - 1) / (n + 1))², the same from either side.
    EXPECT_NEAR(fresnelDielectric(1, 1 / 1.5), 0.04, 1e-12);
    EXPECT_NEAR(fresnelDielectric(1, 1.5), 0.04, 1e-12);
    EXPECT_NEAR(fresnelDielectric(1, 1.0), 0.0, 1e-15); // no interface
    // From inside glass past the critical angle asin(1/1.5) = 41.81 degrees: total reflection.
    const double critical = std::asin(1 / 1.5);
    EXPECT_EQ(fresnelDielectric(std::cos(critical + 0.01), 1.5), 1.0);
    EXPECT_LT(fresnelDielectric(std::cos(critical - 0.01), 1.5), 1.0);
    // Grazing incidence from outside reflects everything.
    EXPECT_NEAR(fresnelDielectric(1e-9, 1 / 1.5), 1.0, 1e-6);
    // Snell: sin(t) = sin(i) / n, in the plane of incidence, past the surface.
    const double i = 0.6;
    const vec3 d(std::sin(i), -std::cos(i), 0), n(0, 1, 0);
    const vec3 t = refractDirection(d, n, 1 / 1.5, std::cos(i));
    EXPECT_NEAR(t.x, std::sin(i) / 1.5, 1e-12);
    EXPECT_LT(t.y, 0);
    EXPECT_NEAR(t.z, 0, 1e-15);
    EXPECT_NEAR(glm::length(t), 1, 1e-12);
}

// The split at a glass surface takes Fresnel's reflectance for the angle it is met at, checked
// against the textbook's angle form: rs = -sin(i - t) / sin(i + t), rp = tan(i - t) / tan(i + t),
// R = (rs² + rp²) / 2, with Snell's sin i = n sin t; into glass of index 1.5 at 45 degrees
// (R = 0.0502) and out of it at 30 degrees inside (below the critical angle of 41.8 degrees).
TEST(Fresnel, GlassSplitReflectsFresnelsShareAtAnAngle) {
    auto angleForm = [](double i, double t) {
        const double rs = -std::sin(i - t) / std::sin(i + t),
                     rp = std::tan(i - t) / std::tan(i + t);
        return 0.5 * (rs * rs + rp * rp);
    };
    const vec3 n(0, 1, 0);
    const double in = pi / 4, inT = std::asin(std::sin(in) / 1.5);
    const GlassSplit into = glassSplit(glm::normalize(vec3(1, -1, 0)), n, n, 1.5);
    EXPECT_TRUE(into.entering);
    EXPECT_NEAR(into.reflectance, angleForm(in, inT), 1e-12);
    EXPECT_NEAR(into.reflectance, 0.0502, 1e-4);
    const double out = pi / 6, outT = std::asin(1.5 * std::sin(out));
    const GlassSplit leaving = glassSplit(vec3(std::sin(out), std::cos(out), 0), n, n, 1.5);
    EXPECT_FALSE(leaving.entering);
    EXPECT_NEAR(leaving.reflectance, angleForm(outT, out), 1e-12);
    EXPECT_GT(leaving.reflectance, 0.01);
}

TEST(TwoPass, SpecularFurnaceEveryPixelSeesTheUniformRadiance) {
    const Scene scene = specularFurnace();
    const Mesh mesh = meshScene(scene, {0.5, 0.25});
    // The exact diffuse solution: B = E / (1 - rho) on the glowing faces, none on mirror and glass.
    std::vector<Radiosity> B;
    for (const Element& e : mesh.elements)
        B.push_back(scene.materialOf(scene.surfaces[size_t(e.surface)]).specular.kind ==
                            SpecularKind::none
                        ? Rgb(eGlow / (1 - rhoGlow))
                        : Rgb(0));
    const TwoPassRenderer renderer(scene, mesh, B);
    TwoPassOptions o;
    o.width = 80, o.height = 60, o.samplesPerPixel = 4;
    o.maxDepth = 64, o.minWeight = 1e-6;
    const TwoPassImage img = renderer.render(furnaceCamera(), o);
    const double exact = eGlow / (pi * (1 - rhoGlow));
    std::map<std::string, int> seen;
    double worst = 0;
    for (int y = 0; y < o.height; ++y)
        for (int x = 0; x < o.width; ++x) {
            const int s = img.surface[size_t(y * o.width + x)];
            ASSERT_GE(s, 0);
            ++seen[scene.surfaces[size_t(s)].name.substr(0, 4)];
            const double err = std::abs(img.radiance.at(x, y)[1] - exact) / exact;
            worst = std::max(worst, err);
        }
    // Both the mirror and the glass fill a good part of the view.
    EXPECT_GT(seen["face"], 500);
    EXPECT_GT(seen["glas"], 500);
    // The tree is deterministic: it drops only branches below the weight limit (1e-6 each) and
    // past the depth limit. Near the glass cube's silhouette, rays enter at grazing incidence and
    // bounce between two faces close to the critical angle, each time reflecting most of their
    // weight: at depth 24 they still lost 1% there, at depth 64 nothing measurable. 1e-4 is the
    // float image's precision and the weights dropped.
    EXPECT_LT(worst, 1e-4);
}

TEST(PathTracer, SpecularFurnaceEveryPixelSeesTheUniformRadiance) {
    const Scene scene = specularFurnace();
    const PathTracer tracer(scene);
    PathTraceOptions o;
    o.width = 48, o.height = 36, o.samplesPerPixel = 16;
    const PathTraceImage img = tracer.render(furnaceCamera(), o);
    Rgb sum(0);
    for (float v : img.radiance.rgb) sum.r += v / 3;
    const double mean = sum.r / double(o.width * o.height);
    const double exact = eGlow / (pi * (1 - rhoGlow));
    // 27 648 paths of relative spread about 1 (the bounce count is geometric): the standard
    // error of the mean is about 0.6%, so 3% is 5 standard errors.
    EXPECT_NEAR(mean, exact, 0.03 * exact);
}

TEST(CornellSpecular, ClosedOutwardSpheresInTheBox) {
    const Scene s = cornellSpecular();
    s.validate();
    const Bounds box = cornellBox().bounds();
    int spheres = 0;
    for (const Surface& surf : s.surfaces) {
        EXPECT_NE(surf.name, "short_block");
        EXPECT_NE(surf.name, "tall_block");
        const SpecularKind kind = s.materialOf(surf).specular.kind;
        if (kind == SpecularKind::none) continue;
        ++spheres;
        // The polygon sphere of radius 100 mm: its area a little below 4 pi r² (inscribed).
        const double area = surf.area(), exact = 4 * pi * 100 * 100;
        EXPECT_LT(area, exact);
        EXPECT_GT(area, 0.99 * exact);
        point3 centre(0);
        size_t n = 0;
        for (auto& p : surf.polygons)
            for (auto& v : p.vertices) centre += v, ++n;
        centre /= double(n);
        for (auto& p : surf.polygons) {
            EXPECT_GT(glm::dot(p.normal, p.centroid - centre), 0) << "a face looks inward";
            for (auto& v : p.vertices)
                for (int c = 0; c < 3; ++c) {
                    EXPECT_GE(v[c], box.lo[c] - 1e-9);
                    EXPECT_LE(v[c], box.hi[c] + 1e-9);
                }
        }
        EXPECT_EQ(s.materialOf(surf).rho, Rgb(0)); // no diffuse part: radiosity sees black
        EXPECT_EQ(surf.name, kind == SpecularKind::mirror ? "mirror_sphere" : "glass_sphere");
    }
    EXPECT_EQ(spheres, 2);
    // Closed: from each sphere's centre every direction meets its own surface from inside.
    const ScenePolygons polys = scenePolygons(s);
    const RayCaster caster(polys.polygons);
    for (const point3 c : {point3(390, 100, 370), point3(170, 100, 170)})
        for (int k = 0; k < 200; ++k) {
            const double u = (k + 0.5) / 200, phi = k * 2.39996;
            const vec3 d(std::sqrt(1 - (2 * u - 1) * (2 * u - 1)) * std::cos(phi), 2 * u - 1,
                         std::sqrt(1 - (2 * u - 1) * (2 * u - 1)) * std::sin(phi));
            const auto hit = caster.intersect(c, d, 0, 1e9);
            ASSERT_TRUE(hit);
            EXPECT_NEAR(hit->t, 100, 1.0); // the facets are within 0.5% of the radius
            EXPECT_GT(glm::dot(polys.polygons[size_t(hit->polygon)].normal, d), 0);
        }
}

TEST(TwoPassPicture, SlicesMakeTheWholeImageAndACameraMoveStartsOver) {
    const Scene scene = specularFurnace();
    const Mesh mesh = meshScene(scene, {0.5, 0.25});
    const TwoPassRenderer renderer(scene, mesh,
                                   std::vector<Radiosity>(mesh.elements.size(), Rgb(1)));
    TwoPassPicture picture;
    Camera cam = furnaceCamera();
    EXPECT_TRUE(picture.follow(&renderer, cam, 40, 50));
    EXPECT_FALSE(picture.follow(&renderer, cam, 40, 50));
    const Tonemap tm{3};
    int slices = 0;
    while (!picture.done()) EXPECT_EQ(picture.trace(0, tm), std::min(16, 50 - 16 * slices++));
    EXPECT_EQ(slices, 4);
    TwoPassOptions o = picture.options();
    const TwoPassImage whole = renderer.render(cam, o);
    for (int y = 0; y < 50; ++y)
        for (int x = 0; x < 40; ++x)
            for (int band = 0; band < 3; ++band)
                ASSERT_EQ(picture.bytes().at(x, y)[band],
                          toByte(whole.radiance.at(x, y)[band], tm));
    EXPECT_DOUBLE_EQ(picture.rays(), whole.raysCast);
    cam.eye.x += 0.01;
    EXPECT_TRUE(picture.follow(&renderer, cam, 40, 50));
    EXPECT_EQ(picture.rows(), 0);
}

TEST(TwoPassPicture, ARayBackFromTheMirrorSphereLeavesThroughTheOpening) {
    const Scene scene = cornellSpecular();
    const Mesh mesh = meshScene(scene, {200, 100});
    const TwoPassRenderer renderer(scene, mesh, std::vector<Radiosity>(mesh.elements.size()));
    const point3 eye = scene.viewCamera().eye;
    // At the mirror sphere's centre as the eye sees it: reflected straight back, out of the box.
    const PixelRayTree back = pixelRayTree(&renderer, eye, point3(390, 100, 370) - eye, {});
    ASSERT_GE(back.segments.size(), 2u);
    EXPECT_EQ(back.note, PixelRayTree::backOut);
    // At the back wall: read there, nothing to say.
    const PixelRayTree wall = pixelRayTree(&renderer, eye, point3(278, 400, 559.2) - eye, {});
    EXPECT_EQ(wall.note, PixelRayTree::none);
    EXPECT_EQ(wall.firstDiffuse, 0);
    // No solution yet: the eye ray alone, to be drawn.
    const PixelRayTree none = pixelRayTree(nullptr, eye, {0, 0, 1}, {});
    ASSERT_EQ(none.segments.size(), 1u);
    EXPECT_EQ(none.segments[0].to, eye + vec3(0, 0, 1));
}
