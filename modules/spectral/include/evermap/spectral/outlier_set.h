// The outlier set of a FreMEn model (Krajník et al., ICRA 2014, §III-B):
// the sorted sample positions where a binary "error" signal e(i) changes
// value, with e(-1) = 0. For a model, e(i) = s(i) XOR s'(i) (measured state
// XOR model state), so the set makes the model lossless; the uniform model
// also uses the same structure for its gap set (e(i) = "sample i unknown").
//
// "Is sample i an outlier" is e(i) = parity of the number of boundaries
// <= i: one binary search, O(log n). The set is a plain sorted vector in
// memory and Δ-encoded varints on disk.
//
// Serialized layout (ByteWriter):
//   VarU64 count
//   count × VarU64 d_k = p_k − p_{k−1} − 1   (p_{−1} = −1; positions strictly
//                                             increase, so every d_k >= 0)
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "evermap/core/byte_io.h"

namespace evermap::spectral {

class OutlierSet {
 public:
  OutlierSet() = default;
  // From strictly increasing, non-negative positions (std::invalid_argument
  // otherwise).
  explicit OutlierSet(std::vector<int64_t> boundaries);
  // The boundaries of a 0/1 error signal (any non-zero byte counts as 1).
  static OutlierSet FromErrorSignal(std::span<const uint8_t> error);
  // The boundaries of (a XOR b), given the boundaries of a and of b: the
  // symmetric difference of the two sorted sets.
  static std::vector<int64_t> SymmetricDifference(std::span<const int64_t> a,
                                                  std::span<const int64_t> b);

  // Number of boundaries <= i.
  size_t CountUpTo(int64_t i) const;
  // e(i): true if sample i is an outlier (inside an odd interval).
  bool Contains(int64_t i) const { return (CountUpTo(i) & 1) != 0; }
  // e after the last boundary (the value for every i >= back()).
  bool FinalValue() const { return (boundaries_.size() & 1) != 0; }
  // Sets e(i) for a sample i past every boundary (i > back()): appends i as a
  // boundary iff the value changes. Throws std::invalid_argument if i <= back().
  void AppendValue(int64_t i, bool value);
  // Appends a boundary (must be > back(); std::invalid_argument otherwise).
  void AppendBoundary(int64_t i);

  // Number of samples i in [0, n) with e(i) = 1.
  int64_t CountInside(int64_t n) const;
  // The intervals [begin, end) of e = 1, clipped to [0, n).
  template <class F>
  void ForEachInterval(int64_t n, F&& f) const {
    for (size_t k = 0; k < boundaries_.size(); k += 2) {
      const int64_t begin = boundaries_[k];
      if (begin >= n) break;
      const int64_t end = k + 1 < boundaries_.size() ? std::min(boundaries_[k + 1], n) : n;
      f(begin, end);
    }
  }

  std::span<const int64_t> boundaries() const { return boundaries_; }
  size_t size() const { return boundaries_.size(); }
  bool empty() const { return boundaries_.empty(); }
  int64_t back() const { return boundaries_.back(); }
  void clear() { boundaries_.clear(); }
  friend bool operator==(const OutlierSet&, const OutlierSet&) = default;

  void Serialize(ByteWriter& out) const;
  // Reads the layout above; every position must be < `limit` (the sample
  // count). Throws DataError (via in.Fail) naming `what` otherwise.
  static OutlierSet Deserialize(ByteReader& in, int64_t limit, std::string_view what = "outlier set");

 private:
  std::vector<int64_t> boundaries_;
};

}  // namespace evermap::spectral
