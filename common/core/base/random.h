// The random numbers of the Monte-Carlo passes (the path tracer, the two-pass renderer, the
// final gather): a small fast generator (SplitMix64), one stream per pixel or per point so that a
// result does not depend on how the threads share the work, stratified samples and the
// cosine-weighted directions of a Lambertian hemisphere. GL-free, header only.
#pragma once

#include "core/geometry/math.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace rad {

// One step of SplitMix64 (Steele, Lea and Flood 2014): advances `state` and returns 64 bits.
inline std::uint64_t splitMix64(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

// A double uniform in [0, 1) from the top 53 bits of the next number of `state`.
inline double uniform01(std::uint64_t& state) {
    return double(splitMix64(state) >> 11) * 0x1.0p-53;
}

// The finaliser of SplitMix64: a bijection of 64-bit words that mixes every bit into every bit.
inline std::uint64_t mix64(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

// The start of stream `index` (a pixel, a vertex) of a run seeded with `seed`. SplitMix64 steps
// its state by a fixed constant, so streams started `index * constant` apart would be the same
// sequence shifted: neighbouring pixels would get the same random numbers one draw apart and
// their errors would be alike, not independent (a surface's mean over many pixels would be as
// noisy as a few pixels). The start is therefore a full hash of (seed, index).
inline std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t index) {
    return mix64(mix64(seed + 0x632BE59BD9B4E019ull) ^ (index * 0x9E3779B97F4A7C15ull));
}

// The side k of the k x k strata of `samples` samples (rounded to a square, at least 1).
inline int strataSide(int samples) {
    return std::max(1, int(std::lround(std::sqrt(double(samples)))));
}

// A coordinate in stratum `cell` of `side` equal strata of [0, 1), at u in [0, 1) inside it.
inline double stratified(int cell, int side, double u) {
    return (cell + u) / side;
}

// Two unit tangents t1, t2 with t1 x t2 = n for a unit normal n: t1 is n crossed with the world
// x axis, or with y where n is close to x (|n.x| > 0.5). (Not core/geometry/tangent_frame.h's
// frame, which takes the axis least aligned with n: this one is kept because the renderers' sample
// sequences, and so their images, are laid out in it.)
struct ShadingBasis {
    vec3 t1, t2;
};
inline ShadingBasis shadingBasis(const vec3& n) {
    const vec3 t1 = std::abs(n.x) > 0.5 ? glm::normalize(glm::cross(n, vec3(0, 1, 0)))
                                        : glm::normalize(glm::cross(n, vec3(1, 0, 0)));
    return {t1, glm::cross(n, t1)};
}

// A direction of the hemisphere about n with density cos(theta)/pi, from (u1, u2) in [0, 1)²
// (Malley's method: a uniform point of the unit disc, sqrt(u1) from the centre, lifted to the
// hemisphere); cos(theta) = sqrt(1 - u1). t1, t2, n orthonormal.
inline vec3 cosineDirection(const vec3& n, const vec3& t1, const vec3& t2, double u1, double u2) {
    const double sr = std::sqrt(u1), phi = 2 * pi * u2;
    return sr * std::cos(phi) * t1 + sr * std::sin(phi) * t2 + std::sqrt(std::max(0.0, 1 - u1)) * n;
}
inline vec3 cosineDirection(const vec3& n, double u1, double u2) {
    const ShadingBasis b = shadingBasis(n);
    return cosineDirection(n, b.t1, b.t2, u1, u2);
}

} // namespace rad
