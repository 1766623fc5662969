// Step 13's correctness claim: on cornell-specular, the two-pass image (a progressive hemicube
// solve, then the ray tracer of core/render/two_pass.h) against the reference path tracer
// extended with mirror and glass (core/render/path_tracer.h), which shares no mesh, no form
// factor and no radiosity with it. Two references from the same tracer:
//  - restricted (PathTraceOptions::specularAfterDiffuse = false): the paths the two-pass method
//    computes, eye -> mirror/glass* -> diffuse+ -> light. Every diffuse surface agrees within 3%
//    (per band, per-pixel means), the mirror sphere's and the glass sphere's pixels within 5%:
//    this checks the two passes themselves;
//  - full transport: the difference from the restricted one is what the method misses, the light
//    that reaches a diffuse surface through a specular bounce. Its clearest part is the caustic
//    region, the floor in the glass sphere's shadow (a disc of radius 200 mm about the point of
//    the floor in line with the light's centre and the sphere's centre, penumbra included),
//    where the glass focuses the light: there the full image is far brighter. Measured, the
//    same paths also add 10-30% to every other surface of this scene (the mirror sphere throws
//    light onto the ceiling, the caustic lights the room), so the full reference is compared
//    for its sign and printed, not held to 3% (docs/COURSE.md, step 13);
//  - with specular paths in the radiosity pass (extended form factors, core/render/
//    specular_paths.h), the full reference is the one to match, and it does (below).
#include "core/mesh/mesh.h"
#include "core/render/path_tracer.h"
#include "core/render/specular_paths.h"
#include "core/render/two_pass.h"
#include "core/scene/builtin_scenes.h"
#include "core/solvers/progressive.h"
#include "gl/hemicube_renderer.h"
#include "shell/common/headless.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

using namespace rad;

namespace {

// The centre of the caustic region on the floor (y = 0), and its radius, mm.
glm::dvec2 causticCentre() {
    const point3 light(278, 548.8, 279.5), sphere(170, 100, 170);
    const vec3 d = sphere - light;
    const point3 floor = light + (light.y / -d.y) * d;
    return {floor.x, floor.z};
}
constexpr double causticRadius = 200;

// The three images of the same view: the two-pass one over a progressive hemicube solve, and the
// path tracer's restricted (the two-pass paths only) and full-transport references.
struct Renders {
    TwoPassImage twoPass;
    PathTraceImage restricted, full;
};

Renders renderAll(const Scene& scene, const Camera& camera, int w, int h) {
    const auto ctx = makeHeadlessContext(16, 16);
    const Mesh mesh = meshScene(scene, {100, 25}); // as the Cornell reference test
    HemicubeSettings hs;
    hs.resolution = 128;
    HemicubeRow rows(mesh, hs);
    ProgressiveOptions po;
    po.stopFraction = 1e-3;
    ProgressiveSolver solver(mesh, rows, po);
    solver.solve();

    Renders r;
    const TwoPassRenderer twoPass(scene, mesh, solver.radiosity());
    TwoPassOptions to;
    to.width = w, to.height = h, to.samplesPerPixel = 64;
    r.twoPass = twoPass.render(camera, to);
    const PathTracer tracer(scene);
    PathTraceOptions pt;
    pt.width = w, pt.height = h, pt.samplesPerPixel = 64, pt.seed = 7;
    pt.specularAfterDiffuse = false;
    r.restricted = tracer.render(camera, pt);
    pt.samplesPerPixel = 16, pt.seed = 8, pt.specularAfterDiffuse = true;
    r.full = tracer.render(camera, pt);
    return r;
}

int surfaceNamed(const Scene& scene, const std::string& name) {
    for (size_t s = 0; s < scene.surfaces.size(); ++s)
        if (scene.surfaces[s].name == name) return int(s);
    return -1;
}

// The caustic pixels: floor pixels whose centre ray meets the floor inside the disc get the id
// `caustic`; returns how many.
int markCaustic(std::vector<int>& ids, int floorId, int caustic, const Camera& camera, int w,
                int h) {
    int causticPixels = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            int& id = ids[size_t(y * w + x)];
            if (id != floorId) continue;
            const vec3 d = TwoPassRenderer::pixelDirection(camera, w, h, x + 0.5, y + 0.5);
            const point3 p = camera.eye + (-camera.eye.y / d.y) * d; // the floor is y = 0
            if (glm::length(glm::dvec2(p.x, p.z) - causticCentre()) < causticRadius)
                id = caustic, ++causticPixels;
        }
    return causticPixels;
}

} // namespace

TEST(TwoPassReference, CornellSpecularMatchesThePathTracerAwayFromTheCaustic) {
    const Scene scene = cornellSpecular();
    const Camera camera = scene.viewCamera();
    const int w = 200, h = 200;
    const Renders r = renderAll(scene, camera, w, h);
    const int mirrorId = surfaceNamed(scene, "mirror_sphere");
    const int glassId = surfaceNamed(scene, "glass_sphere");
    const int surfaces = int(scene.surfaces.size()), caustic = surfaces; // an id of its own
    std::vector<int> ids = r.restricted.surface;
    ASSERT_EQ(ids, r.twoPass.surface)
        << "the two renderers see different surfaces at pixel centres";
    ASSERT_GT(markCaustic(ids, surfaceNamed(scene, "floor"), caustic, camera, w, h), 500);
    std::vector<Rgb> meanA, meanB, meanFull;
    std::vector<int> countA, countB, countFull;
    surfacePixelMeans(r.twoPass.radiance, ids, surfaces + 1, meanA, countA);
    surfacePixelMeans(r.restricted.radiance, ids, surfaces + 1, meanB, countB);
    surfacePixelMeans(r.full.radiance, ids, surfaces + 1, meanFull, countFull);
    for (int s = 0; s <= surfaces; ++s) {
        const std::string name = s == caustic ? "caustic" : scene.surfaces[size_t(s)].name;
        if (countA[size_t(s)] < 50) continue; // the ceiling's thin strips
        // Tolerances: 3% for diffuse surfaces, 5% for the spheres' pixels (the goals of step
        // 13). They hold the radiosity mesh's error (the plain Cornell box is within 1% but for
        // a block face at 2.6%), the Gouraud interpolation seen in the mirror and through the
        // glass, and the path tracer's noise (64 paths in each of more than 1000 pixels: well
        // below 1% on a mean).
        // The caustic region is the glass sphere's shadow: there 25 mm elements blur the
        // contact shadow and penumbra (measured -3.1%), so it is held to 5% like the spheres.
        // The mirror's mean is dominated by the light's small bright image in it: 64 samples a
        // pixel bring its sampling noise to about 1% (at 4 it was 6%).
        const double tol = (s == mirrorId || s == glassId || s == caustic) ? 0.05 : 0.03;
        for (int c = 0; c < 3; ++c) {
            const double ref = meanB[size_t(s)][c], got = meanA[size_t(s)][c];
            const double all = meanFull[size_t(s)][c];
            std::printf("%-14s band %d: two-pass %8.4f  restricted %8.4f (%+.2f%%)  full %8.4f "
                        "(%+.1f%%), %d px\n",
                        name.c_str(), c, got, ref, 100 * (got - ref) / ref, all,
                        100 * (all - ref) / ref, countA[size_t(s)]);
            EXPECT_NEAR(got, ref, tol * ref) << name << " band " << c;
            // Full transport only adds light (16 paths a pixel: 3% of noise allowed).
            EXPECT_GT(all, 0.97 * ref) << name << " band " << c;
            // The caustic: light focused by the glass, which the two-pass method misses.
            if (s == caustic) {
                EXPECT_GT(all, 1.5 * got) << "band " << c;
            }
        }
    }
}

// Step 13 with specular paths in the radiosity pass (core/render/specular_paths.h: extended form
// factors by rays that continue at mirrors and glass): the same solve and second pass, against
// the full-transport reference, which now holds the paths the radiosity pass computes. Solved
// once for the two views below.
namespace {

struct ExtendedSolve {
    Scene scene = cornellSpecular();
    Mesh mesh;
    std::vector<Radiosity> B;
};

const ExtendedSolve& extendedSolve() {
    static const ExtendedSolve solved = [] {
        ExtendedSolve r;
        const auto ctx = makeHeadlessContext(16, 16);
        r.mesh = meshScene(r.scene, {100, 25});
        HemicubeSettings hs;
        hs.resolution = 128;
        SpecularPathOptions so;
        so.rays = 65536;
        SpecularPathRow rows(r.scene, r.mesh, std::make_unique<HemicubeRow>(r.mesh, hs), so);
        ProgressiveOptions po;
        po.stopFraction = 1e-3;
        ProgressiveSolver solver(r.mesh, rows, po);
        solver.solve();
        r.B = solver.radiosity();
        return r;
    }();
    return solved;
}

// The full-transport reference in four batches of independent seeds: per surface the mean of
// the four and its own noise, the standard error of that mean from the batches' spread (three
// degrees of freedom: a rough figure, printed beside each comparison); and the two halves (batches
// 0 + 1, 2 + 3) for the image RMSE less the reference's noise.
struct Reference {
    ImageF half[2];
    std::vector<int> ids;
    std::vector<Rgb> mean, noise;
    std::vector<int> count;
};

Reference fullReference(const Scene& scene, const Camera& camera, int w, int h, int spp,
                        int surfaces, const std::function<void(std::vector<int>&)>& mark = {}) {
    constexpr int batches = 4;
    Reference r;
    const PathTracer tracer(scene);
    PathTraceOptions pt;
    pt.width = w, pt.height = h, pt.samplesPerPixel = spp / batches;
    std::vector<Rgb> m[batches];
    for (int k = 0; k < batches; ++k) {
        pt.seed = 8 + std::uint64_t(k);
        const PathTraceImage batch = tracer.render(camera, pt);
        if (k == 0) {
            r.ids = batch.surface;
            if (mark) mark(r.ids);
            r.half[0] = r.half[1] = ImageF(w, h);
        }
        surfacePixelMeans(batch.radiance, r.ids, surfaces, m[k], r.count);
        std::vector<float>& half = r.half[k / 2].rgb;
        for (size_t i = 0; i < half.size(); ++i) half[i] += batch.radiance.rgb[i] / 2;
    }
    r.mean.assign(size_t(surfaces), Rgb(0)), r.noise.assign(size_t(surfaces), Rgb(0));
    for (size_t s = 0; s < size_t(surfaces); ++s)
        for (int c = 0; c < 3; ++c) {
            double sum = 0, sq = 0;
            for (const auto& b : m) sum += b[s][c];
            const double mean = sum / batches;
            for (const auto& b : m) sq += (b[s][c] - mean) * (b[s][c] - mean);
            r.mean[s][c] = mean;
            r.noise[s][c] = std::sqrt(sq / (batches - 1) / batches);
        }
    return r;
}

} // namespace

// The room from the scene's camera. Measured (the reference's own noise, printed beside each
// mean, in brackets): the walls and the floor within 0.7% (0.3-0.6%), the caustic region -2.2 to
// -2.4% (2-2.5%), the spheres' pixels within 2.3% (0.5-0.9%), the ceiling +1.5 to +2.2%
// (1.3-2.4%: it sees the lamp in the mirror sphere, found by chance, so its 2% is checked in the
// view below; here it is held to 4%). The ceiling was -6 to -8% while each shot's specular rays
// left its patch uniformly: the floor patch under the glass sphere, whose light is in its
// caustic right under the sphere, sent it from all over the patch, and far less of it went up
// through the glass and back to the ceiling around the lamp; they now leave each element in
// proportion to its unshot power (Shooter::elementPower), as the solver shoots. The floor was
// -1.5%: the light a patch sends back to itself by way of a sphere resting on it was skipped; it
// now counts. Image RMSE (the reference's noise taken out, as `radiosity compare --reference2`):
// 37% over the whole image, 27 points of it in the caustic region, where the glass focuses the
// lamp into a spot of about 40 mm that 25 mm elements with Gouraud shading draw as a smooth glow
// (its mean is right, its shape is not: a caustic photon map in the second pass would draw it),
// 10 in the mirror sphere's pixels; 7.7% over the diffuse surfaces away from the caustic (the
// reference's per-pixel noise, 58% at 32 paths, leaves that figure a few points uncertain: 4.4%
// against 256-path halves). Held: 45% and 10%.
TEST(TwoPassReference, SpecularPathsBringTheRoomToFullTransport) {
    const ExtendedSolve& solved = extendedSolve();
    const Scene& scene = solved.scene;
    const Camera camera = scene.viewCamera();
    const int w = 160, h = 160;
    const TwoPassRenderer twoPass(scene, solved.mesh, solved.B);
    TwoPassOptions to;
    to.width = w, to.height = h, to.samplesPerPixel = 16;
    const TwoPassImage extended = twoPass.render(camera, to);
    const int surfaces = int(scene.surfaces.size()), caustic = surfaces;
    int causticPixels = 0;
    const Reference ref = fullReference(scene, camera, w, h, 64, surfaces + 1, [&](auto& ids) {
        causticPixels = markCaustic(ids, surfaceNamed(scene, "floor"), caustic, camera, w, h);
    });
    ASSERT_GT(causticPixels, 300);
    std::vector<Rgb> meanA;
    std::vector<int> countA;
    surfacePixelMeans(extended.radiance, ref.ids, surfaces + 1, meanA, countA);
    for (int s = 0; s <= surfaces; ++s) {
        const std::string name = s == caustic ? "caustic" : scene.surfaces[size_t(s)].name;
        if (countA[size_t(s)] < 50) continue;
        for (int c = 0; c < 3; ++c) {
            const double want = ref.mean[size_t(s)][c], got = meanA[size_t(s)][c];
            std::printf("%-14s band %d: extended two-pass %8.4f  full %8.4f +- %.2f%% (%+.2f%%), "
                        "%d px\n",
                        name.c_str(), c, got, want, 100 * ref.noise[size_t(s)][c] / want,
                        100 * (got - want) / want, countA[size_t(s)]);
            // The goals of step 13: every diffuse surface within 2% (the ceiling: below), the
            // caustic within 10% (held to 5%); the spheres' pixels 5%.
            const bool ceiling = name == "ceiling";
            const bool loose = s == caustic || name == "mirror_sphere" || name == "glass_sphere";
            const double tol = ceiling ? 0.04 : loose ? 0.05 : 0.02;
            EXPECT_NEAR(got, want, tol * want) << name << " band " << c;
        }
    }
    // The image RMSE over the interior pixels of the non-emitting surfaces, relative to the
    // reference's mean there, less the reference's noise (the mean of (a - r1)(a - r2) over two
    // references of independent noise is the squared error against the noiseless image); the
    // whole image, and the diffuse surfaces away from the caustic region.
    const int light = surfaceNamed(scene, "light");
    const int mirror = surfaceNamed(scene, "mirror_sphere"),
              glass = surfaceNamed(scene, "glass_sphere");
    struct Sums {
        double cross = 0, noise = 0, sum = 0, n = 0;
        double rmse() const { return std::sqrt(std::max(0.0, cross / n)) / (sum / n); }
    } all, diffuse;
    for (int y = 1; y + 1 < h; ++y)
        for (int x = 1; x + 1 < w; ++x) {
            const int s = ref.ids[size_t(y * w + x)];
            if (s < 0 || s == light || !interiorPixel(ref.ids, nullptr, w, h, x, y)) continue;
            const float *a = extended.radiance.at(x, y), *r1 = ref.half[0].at(x, y),
                        *r2 = ref.half[1].at(x, y);
            for (Sums* t : {&all, &diffuse}) {
                if (t == &diffuse && (s == caustic || s == mirror || s == glass)) continue;
                for (int c = 0; c < 3; ++c) {
                    t->cross += double(a[c] - r1[c]) * (a[c] - r2[c]);
                    t->noise += 0.5 * double(r1[c] - r2[c]) * (r1[c] - r2[c]);
                    t->sum += 0.5 * (r1[c] + r2[c]), t->n += 1;
                }
            }
        }
    std::printf("image RMSE %.2f%%, the diffuse surfaces away from the caustic %.2f%% (the "
                "reference's per-pixel noise, one half: %.1f%%)\n",
                100 * all.rmse(), 100 * diffuse.rmse(),
                100 * std::sqrt(all.noise / all.n) / (all.sum / all.n));
    EXPECT_LE(all.rmse(), 0.45);
    EXPECT_LE(diffuse.rmse(), 0.10);
}

// The ceiling alone, seen from the floor below the lamp (50 degrees: the ceiling fills the view,
// the lamp in its middle), so that nearly every path of the reference lands on it: 64 x 64 pixels
// of 256 paths, a million paths, bring the reference's noise on its mean to 0.2-0.4%. Measured:
// -0.3 to -0.9%, held to the goal's 2%.
TEST(TwoPassReference, SpecularPathsLightTheCeilingAsFullTransport) {
    const ExtendedSolve& solved = extendedSolve();
    const Scene& scene = solved.scene;
    Camera camera;
    camera.eye = {278, 1, 279.5};
    camera.target = {278, 548.8, 279.5};
    camera.up = {0, 0, 1};
    camera.fovYDegrees = 50;
    const int w = 64, h = 64;
    const TwoPassRenderer twoPass(scene, solved.mesh, solved.B);
    TwoPassOptions to;
    to.width = w, to.height = h, to.samplesPerPixel = 4;
    const TwoPassImage extended = twoPass.render(camera, to);
    const int surfaces = int(scene.surfaces.size()), ceiling = surfaceNamed(scene, "ceiling");
    const Reference ref = fullReference(scene, camera, w, h, 256, surfaces);
    std::vector<Rgb> meanA;
    std::vector<int> countA;
    surfacePixelMeans(extended.radiance, ref.ids, surfaces, meanA, countA);
    ASSERT_GT(countA[size_t(ceiling)], 2500);
    for (int c = 0; c < 3; ++c) {
        const double want = ref.mean[size_t(ceiling)][c], got = meanA[size_t(ceiling)][c];
        std::printf("ceiling band %d: extended two-pass %8.5f  full %8.5f +- %.2f%% (%+.2f%%), "
                    "%d px\n",
                    c, got, want, 100 * ref.noise[size_t(ceiling)][c] / want,
                    100 * (got - want) / want, countA[size_t(ceiling)]);
        EXPECT_NEAR(got, want, 0.02 * want) << "band " << c;
    }
}
