// The reference path tracer (core/render/path_tracer.h) on the one scene whose every pixel is
// known exactly: the furnace. A closed cube whose faces all emit E and reflect rho has
// B = E + rho B everywhere, so B = E / (1 - rho) and every pixel sees L = E / (pi (1 - rho)),
// whatever the geometry: a bias anywhere in the estimator (a lost bounce, a double-counted
// emitter, a wrong kernel, a biased roulette) moves the image off that value.
#include "core/render/path_tracer.h"

#include "core/scene/builtin_scenes.h"

#include <gtest/gtest.h>

using namespace rad;

namespace {
Scene furnace(double rho, double e) {
    Scene s;
    Material m;
    m.name = "glow";
    m.rho = Rgb(rho, rho * 0.5, 0.0);
    m.emission = Rgb(e, e, e);
    const int mat = s.addMaterial(m);
    // A unit cube seen from inside: each face's normal points inwards.
    const point3 c[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                         {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    const int faces[6][4] = {{0, 1, 2, 3}, {4, 7, 6, 5}, {0, 4, 5, 1},
                             {3, 2, 6, 7}, {0, 3, 7, 4}, {1, 5, 6, 2}};
    for (int f = 0; f < 6; ++f) {
        std::vector<point3> loop;
        for (int k = 0; k < 4; ++k) loop.push_back(c[faces[f][k]]);
        s.addSurface("face" + std::to_string(f), mat, {loop});
    }
    return s;
}
} // namespace

TEST(PathTracer, FurnaceEveryPixelSeesEOverPiOneMinusRho) {
    const double rho = 0.6, e = 2.0;
    const Scene scene = furnace(rho, e);
    // The faces' normals must face the inside, or every pixel is a black back face.
    ASSERT_GT(scene.surfaces[0].polygons[0].normal.z, 0.5); // the floor z = 0 faces +z
    const PathTracer tracer(scene);
    Camera cam;
    cam.eye = {0.5, 0.5, 0.9};
    cam.target = {0.5, 0.5, 0};
    cam.fovYDegrees = 90;
    PathTraceOptions o;
    o.width = 64, o.height = 48, o.samplesPerPixel = 16;
    const PathTraceImage img = tracer.render(cam, o);
    Rgb sum{0, 0, 0};
    for (int y = 0; y < o.height; ++y)
        for (int x = 0; x < o.width; ++x) {
            const float* p = img.radiance.at(x, y);
            sum += Rgb(p[0], p[1], p[2]);
            ASSERT_GE(img.surface[size_t(y * o.width + x)], 0) << "a pixel sees out of the cube";
        }
    const Rgb mean = sum / double(o.width * o.height);
    const Rgb exact = Rgb(e) / (pi * (Rgb(1) - Rgb(rho, rho * 0.5, 0.0)));
    // 49 152 paths; one path's radiance has a relative spread of about 1 (the geometric number
    // of bounces): the standard error of the mean is about 0.5%, so 2% is 4 standard errors.
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean[c], exact[c], 0.02 * exact[c]) << "band " << c;
    EXPECT_GT(img.raysCast, double(o.width * o.height * o.samplesPerPixel));
}

TEST(PathTracer, SurfacePixelMeansLeaveOutBoundaries) {
    // A 5x4 image: surface 0 on the left three columns, 1 on the right two. Only pixels whose
    // 3x3 neighbourhood is one surface count: (1,1), (1,2) for surface 0, none for 1.
    ImageF img(5, 4);
    std::vector<int> surf(20);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 5; ++x) {
            surf[size_t(y * 5 + x)] = x < 3 ? 0 : 1;
            img.at(x, y)[0] = float(x + 10 * y);
        }
    std::vector<Rgb> means;
    std::vector<int> counts;
    surfacePixelMeans(img, surf, 2, means, counts);
    EXPECT_EQ(counts[0], 2);
    EXPECT_EQ(counts[1], 0);
    EXPECT_DOUBLE_EQ(means[0].r, (11.0 + 21.0) / 2);
}
