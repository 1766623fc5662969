// Independent random streams for many pixels, vertices or links from one seed.
// The generators of the suite (SplitMix64) step their state by a fixed odd constant, so two
// streams started at states that differ by a multiple of that constant are the same sequence
// shifted: seeding pixel i with `seed + i * step` would give neighbouring pixels the same random
// numbers one draw apart, and their errors would be alike instead of independent (a surface's
// mean over many pixels would then be as noisy as a few pixels). Each stream's first state is
// therefore a full hash of (seed, index).
#pragma once

#include <cstdint>

namespace rad {

// The finaliser of SplitMix64: a bijection of 64-bit words that mixes every bit into every bit.
constexpr std::uint64_t mix64(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

// The first state of stream `index` of the random numbers seeded by `seed`.
constexpr std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t index) {
    return mix64(mix64(seed + 0x632BE59BD9B4E019ull) ^ (index * 0x9E3779B97F4A7C15ull));
}

} // namespace rad
