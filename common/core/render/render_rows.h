// The image loop the ray-traced renderers share (the path tracer, the two-pass renderer of step
// 13): the eye's ray through a point of the image, and rows of pixels rendered in parallel, each
// pixel the mean of k x k stratified samples drawn from its own random stream, so that an image
// does not depend on how the threads share the rows.
#pragma once

#include "core/base/parallel_for.h"
#include "core/base/random.h"
#include "core/display/camera.h"
#include "core/io/image.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>

namespace rad {

// The rays from the eye of a camera through a width x height image, as the GL display's lookAt
// and perspective (core/display/camera_matrices): (px, py) in pixels, (0, 0) the top left
// corner, (x + 0.5, y + 0.5) the centre of pixel (x, y).
struct EyeRays {
    EyeRays(const Camera& camera, int width, int height)
        : w(width), h(height), f(camera.forward()), r(glm::normalize(glm::cross(f, camera.up))),
          u(glm::cross(r, f)), tanY(std::tan(glm::radians(camera.fovYDegrees) / 2)),
          tanX(tanY * double(width) / double(height)) {}
    vec3 direction(double px, double py) const {
        const double sx = (2 * px / w - 1) * tanX, sy = (1 - 2 * py / h) * tanY;
        return glm::normalize(f + sx * r + sy * u);
    }
    int w, h;
    vec3 f, r, u;
    double tanY, tanX;
};

// Renders rows [rowBegin, rowEnd) of `image` (its size is the image's) in parallel: pixel (x, y)
// is the mean of strataSide(samplesPerPixel)² samples, one per stratum of the pixel, drawn from
// the stream streamSeed(seed, y * width + x); sample(px, py, state, rays) returns the radiance
// along the eye's ray through image point (px, py), drawing further numbers from `state` and
// counting its rays in `rays`. afterRow(y) runs on the row's thread once the row is written.
// Returns the rays counted.
template <class Sample, class AfterRow>
double renderPixelRows(ImageF& image, int rowBegin, int rowEnd, int samplesPerPixel,
                       std::uint64_t seed, Sample&& sample, AfterRow&& afterRow) {
    const int w = image.width;
    const int side = strataSide(samplesPerPixel);
    std::atomic<double> total{0};
    parallelFor(
        size_t(std::max(0, rowEnd - rowBegin)),
        [&](size_t row) {
            const int y = rowBegin + int(row);
            double rays = 0;
            for (int x = 0; x < w; ++x) {
                std::uint64_t s =
                    streamSeed(seed, std::uint64_t(y) * std::uint64_t(w) + std::uint64_t(x));
                Rgb sum{0, 0, 0};
                for (int j = 0; j < side; ++j)
                    for (int i = 0; i < side; ++i) {
                        const double px = x + stratified(i, side, uniform01(s));
                        const double py = y + stratified(j, side, uniform01(s));
                        sum += sample(px, py, s, rays);
                    }
                const Rgb l = sum / double(side * side);
                float* o = image.at(x, y);
                o[0] = float(l.r), o[1] = float(l.g), o[2] = float(l.b);
            }
            double expected = total.load();
            while (!total.compare_exchange_weak(expected, expected + rays)) {
            }
            afterRow(y);
        },
        1);
    return total.load();
}

} // namespace rad
