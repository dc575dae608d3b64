#include "evermap/spectral/outlier_set.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace evermap::spectral {

OutlierSet::OutlierSet(std::vector<int64_t> boundaries) : boundaries_(std::move(boundaries)) {
  for (size_t k = 0; k < boundaries_.size(); ++k) {
    if (boundaries_[k] < 0 || (k > 0 && boundaries_[k] <= boundaries_[k - 1])) {
      throw std::invalid_argument("OutlierSet: boundaries must be non-negative and strictly increasing");
    }
  }
}

OutlierSet OutlierSet::FromErrorSignal(std::span<const uint8_t> error) {
  OutlierSet set;
  bool previous = false;
  for (size_t i = 0; i < error.size(); ++i) {
    const bool value = error[i] != 0;
    if (value != previous) set.boundaries_.push_back(static_cast<int64_t>(i));
    previous = value;
  }
  return set;
}

std::vector<int64_t> OutlierSet::SymmetricDifference(std::span<const int64_t> a,
                                                     std::span<const int64_t> b) {
  std::vector<int64_t> out;
  out.reserve(a.size() + b.size());
  std::set_symmetric_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

size_t OutlierSet::CountUpTo(int64_t i) const {
  return static_cast<size_t>(std::upper_bound(boundaries_.begin(), boundaries_.end(), i) -
                             boundaries_.begin());
}

void OutlierSet::AppendBoundary(int64_t i) {
  if (i < 0 || (!boundaries_.empty() && i <= boundaries_.back())) {
    throw std::invalid_argument("OutlierSet: appended boundary " + std::to_string(i) +
                                " is not past the last one");
  }
  boundaries_.push_back(i);
}

void OutlierSet::AppendValue(int64_t i, bool value) {
  if (i < 0 || (!boundaries_.empty() && i <= boundaries_.back())) {
    throw std::invalid_argument("OutlierSet: sample " + std::to_string(i) +
                                " is not past the last boundary");
  }
  if (value != FinalValue()) boundaries_.push_back(i);
}

int64_t OutlierSet::CountInside(int64_t n) const {
  int64_t total = 0;
  ForEachInterval(n, [&](int64_t begin, int64_t end) { total += end - begin; });
  return total;
}

void OutlierSet::Serialize(ByteWriter& out) const {
  out.VarU64(boundaries_.size());
  int64_t previous = -1;
  for (int64_t p : boundaries_) {
    out.VarU64(static_cast<uint64_t>(p - previous - 1));
    previous = p;
  }
}

OutlierSet OutlierSet::Deserialize(ByteReader& in, int64_t limit, std::string_view what) {
  if (limit < 0) in.Fail(std::string(what) + ": negative sample count");
  const uint64_t count = in.ReadCount(1, what);
  if (count > static_cast<uint64_t>(limit)) {
    in.Fail(std::string(what) + ": " + std::to_string(count) + " boundaries for " +
            std::to_string(limit) + " samples");
  }
  OutlierSet set;
  set.boundaries_.reserve(static_cast<size_t>(count));
  int64_t previous = -1;
  for (uint64_t k = 0; k < count; ++k) {
    const size_t at = in.offset();
    const uint64_t delta = in.VarU64();
    // previous + 1 + delta < limit, without overflow (previous + 1 <= limit).
    if (delta >= static_cast<uint64_t>(limit - (previous + 1))) {
      in.FailAt(at, std::string(what) + ": boundary " + std::to_string(k) +
                        " lies beyond the last sample (" + std::to_string(limit) + " samples)");
    }
    previous = previous + 1 + static_cast<int64_t>(delta);
    set.boundaries_.push_back(previous);
  }
  return set;
}

}  // namespace evermap::spectral
