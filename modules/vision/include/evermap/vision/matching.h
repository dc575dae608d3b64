// Descriptor matching: exhaustive nearest-neighbour search with Lowe's ratio
// test and an optional mutual (cross) check.
//
// Binary descriptors are compared by Hamming distance (XOR + popcount, 8
// bytes at a time); 32-byte ORB rows have dedicated kernels chosen at run
// time: AVX-512 VPOPCNTDQ over 8 train rows at once, else unrolled scalar
// POPCNT, else portable code. All kernels give identical results (tested).
// Float descriptors are compared by Euclidean distance. For query row i the best and second-best train rows
// are found in one pass that also records, for every train row, its best
// query row, so the mutual check costs nothing extra.
//
// A match i -> j is accepted when
//   - distance(i, j) <= max_hamming_distance (binary descriptors only),
//   - best < ratio * second_best (skipped if ratio >= 1 or there is only
//     one train row; equal best and second best always fail it),
//   - if mutual: i is also j's nearest query row (ties: lowest index).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "evermap/vision/descriptors.h"
#include "evermap/vision/spherical_view.h"

namespace evermap::config {
class IniSection;
}

namespace evermap::vision {

struct Match {
  uint32_t query = 0;  // row in the query descriptors
  uint32_t train = 0;  // row in the train (stored) descriptors
  float distance = 0;  // Hamming bits (binary) or L2 distance (float)
  friend bool operator==(const Match&, const Match&) = default;
};

// The 32-byte Hamming kernel; kAuto picks the fastest the CPU supports, and
// a kernel the CPU lacks falls back to that choice too.
enum class HammingKernel { kAuto, kPortable, kPopcnt, kAvx512 };
bool HammingKernelAvailable(HammingKernel kernel);

struct MatchOptions {
  double ratio = 0.8;            // Lowe's ratio, in (0, 1]; 1 disables the test
  bool mutual = true;            // require mutual nearest neighbours
  int max_hamming_distance = 64;  // binary descriptors only, in [0, 8 * dims]
  HammingKernel hamming_kernel = HammingKernel::kAuto;  // code only (tests, benchmarks)

  // Keys: ratio, mutual, max_hamming_distance; all optional.
  static MatchOptions FromConfig(const config::IniSection& section);
  std::optional<std::string> Validate() const;
};

// Matches `query` rows against `train` rows; results sorted by query row.
// DataError if the two matrices have different kinds or dims (e.g. views
// from different detectors); an empty side gives no matches.
std::vector<Match> MatchDescriptors(const DescriptorMatrix& query, const DescriptorMatrix& train,
                                    const MatchOptions& options);

// Hamming distance of two equally long byte rows (the matcher's kernel).
int HammingDistance(std::span<const uint8_t> a, std::span<const uint8_t> b);

// One query against many stored views, as one call.
struct ViewMatches {
  size_t view_index = 0;       // position in the `views` argument
  std::vector<Match> matches;  // query rows -> rows of that view
};
// Result i belongs to views[i] (same order, one entry per view, possibly
// with no matches). Views whose descriptors are incompatible with the query
// are a DataError naming the view index; for the SphericalView overload so
// are views from a different detector (orb and orb_upright rows look alike
// but do not compare).
std::vector<ViewMatches> MatchAgainstViews(const DescriptorMatrix& query,
                                           std::span<const DescriptorMatrix* const> views,
                                           const MatchOptions& options);
std::vector<ViewMatches> MatchAgainstViews(const SphericalView& query,
                                           std::span<const SphericalView> views,
                                           const MatchOptions& options);

}  // namespace evermap::vision
