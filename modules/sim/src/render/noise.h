// Integer hashing and value noise for the procedural textures. Pure
// functions of (seed, coordinates): no RNG state, identical on every run.
#pragma once

#include <cmath>
#include <cstdint>

namespace evermap::sim::render {

// A strong 32-bit integer mixer ("lowbias32", Wellons' hash-prospector).
inline std::uint32_t Mix32(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

// Hashes of integer lattice coordinates: one mix of an odd-multiplier
// combination (cheap enough for per-pixel use). Seeds are pre-mixed so that
// nearby seeds give unrelated patterns.
// The *Mixed variants take Mix32(seed) precomputed: per-pixel code hashes
// with seeds that are constant per material, and the seed mix is a third to
// half of a hash's cost.
inline std::uint32_t HashMixed(std::uint32_t mixed_seed, std::int32_t a) {
  return Mix32(mixed_seed + static_cast<std::uint32_t>(a) * 0x9e3779b1U);
}

inline std::uint32_t Hash(std::uint32_t seed, std::int32_t a) { return HashMixed(Mix32(seed), a); }

inline std::uint32_t HashMixed(std::uint32_t mixed_seed, std::int32_t a, std::int32_t b) {
  return Mix32(mixed_seed + static_cast<std::uint32_t>(a) * 0x9e3779b1U + static_cast<std::uint32_t>(b) * 0x85ebca77U);
}

inline std::uint32_t Hash(std::uint32_t seed, std::int32_t a, std::int32_t b) {
  return HashMixed(Mix32(seed), a, b);
}

inline std::uint32_t Hash(std::uint32_t seed, std::int32_t a, std::int32_t b, std::int32_t c) {
  return Hash(Hash(seed, a, b), c);
}

// Uniform in [0, 1) from the top 24 bits of a hash.
// (Through int32, exact below 2^24: converts in one instruction, also in
// vectorised loops.)
inline float Unit(std::uint32_t h) {
  return static_cast<float>(static_cast<std::int32_t>(h >> 8)) * (1.0f / 16777216.0f);
}

// A second, independent uniform from the same hash.
inline float Unit2(std::uint32_t h) { return Unit(Mix32(h ^ 0x5bd1e995U)); }

// floor() without a libm call (the baseline x86-64 target has no roundss);
// exact for |x| < 2^31.
inline std::int32_t FloorInt(float x) {
  const auto i = static_cast<std::int32_t>(x);
  return i - (x < static_cast<float>(i) ? 1 : 0);
}
inline float Floor(float x) { return static_cast<float>(FloorInt(x)); }

inline float Smooth(float t) { return t * t * (3.0f - 2.0f * t); }

// Value noise in [0, 1): smooth interpolation of per-lattice-point hashes,
// lattice spacing 1 in (x, y); ms = Mix32(seed).
inline float ValueNoiseMixed(std::uint32_t ms, float x, float y) {
  const std::int32_t ix = FloorInt(x);
  const std::int32_t iy = FloorInt(y);
  const float fx = Smooth(x - static_cast<float>(ix));
  const float fy = Smooth(y - static_cast<float>(iy));
  const float a = Unit(HashMixed(ms, ix, iy));
  const float b = Unit(HashMixed(ms, ix + 1, iy));
  const float c = Unit(HashMixed(ms, ix, iy + 1));
  const float d = Unit(HashMixed(ms, ix + 1, iy + 1));
  const float ab = a + (b - a) * fx;
  return ab + ((c + (d - c) * fx) - ab) * fy;
}

inline float ValueNoise(std::uint32_t seed, float x, float y) { return ValueNoiseMixed(Mix32(seed), x, y); }

}  // namespace evermap::sim::render
