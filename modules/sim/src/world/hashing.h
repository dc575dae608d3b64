// Stateless randomness for the world's schedules: every random quantity is a
// hash of (seed, purpose, object, day, ...), so the world at time t needs no
// stored generator state and any time can be evaluated in any order.
#pragma once

#include <cstdint>
#include <initializer_list>

namespace evermap::sim::world {

// What a random number is for; distinct tags decorrelate the streams.
enum class Purpose : std::uint64_t {
  kArrival = 1,
  kLunchOut,
  kLunchBack,
  kLeave,
  kAbsent,
  kChairSeated,
  kChairLeft,
  kLaptop,
  kBag,
  kMug,
  kMugDelay,
  kItemPlace,
  kMeetingChair,
  kPosterPhase,
  kPosterLook,
  kCloud,
  kAppearance,
  kLayout,
};

// SplitMix64 finaliser: a fast bijective mixer with good avalanche.
constexpr std::uint64_t Mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Hash of the seed, the purpose and any number of integer keys.
inline std::uint64_t Hash(std::uint64_t seed, Purpose purpose,
                          std::initializer_list<std::int64_t> keys) {
  std::uint64_t h = Mix64(seed ^ Mix64(static_cast<std::uint64_t>(purpose)));
  for (std::int64_t k : keys) h = Mix64(h ^ static_cast<std::uint64_t>(k));
  return h;
}

// Uniform in [0, 1) from a hash (53 mantissa bits).
inline double Unit(std::uint64_t h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }

// Uniform in [-1, 1) from a hash.
inline double Signed(std::uint64_t h) { return 2.0 * Unit(h) - 1.0; }

}  // namespace evermap::sim::world
