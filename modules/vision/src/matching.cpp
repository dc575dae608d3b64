#include "evermap/vision/matching.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/option_table.h"
#include "evermap/core/options.h"
#include "hamming_kernels.h"

namespace evermap::vision {

using config::Range;

namespace {
const config::OptionTable<MatchOptions>& MatchTable() {
  static const config::OptionTable<MatchOptions> table = {
      config::Number("ratio", &MatchOptions::ratio, Range::OpenClosed(0, 1)),
      config::Flag("mutual", &MatchOptions::mutual),
      config::Integer("max_hamming_distance", &MatchOptions::max_hamming_distance,
                      Range::Closed(0, 32768)),
  };
  return table;
}
}  // namespace

MatchOptions MatchOptions::FromConfig(const config::IniSection& s) {
  return config::ReadOptions(s, MatchTable());
}

std::optional<std::string> MatchOptions::Validate() const {
  return config::ValidateOptions(*this, MatchTable()).Error();
}

namespace {

using internal::ColBest;
using internal::HammingAny;
using internal::kNone;
using internal::RowBest;
using internal::Update;

void ScanBinaryAny(const DescriptorMatrix& q, const DescriptorMatrix& t, RowBest* rows,
                   ColBest* cols) {
  const size_t n = static_cast<size_t>(q.dims());
  for (size_t i = 0; i < q.rows(); ++i) {
    const uint8_t* qi = q.binary_data().data() + n * i;
    RowBest row;
    for (size_t j = 0; j < t.rows(); ++j) {
      Update(HammingAny(qi, t.binary_data().data() + n * j, n), static_cast<uint32_t>(i),
             static_cast<uint32_t>(j), row, cols[j]);
    }
    rows[i] = row;
  }
}

// Float rows: squared L2 distances, stored as their float bit patterns
// (order-preserving for non-negative floats) so the same bookkeeping applies.
float SquaredL2(const float* a, const float* b, size_t n) {
  float acc[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  size_t k = 0;
  for (; k + 8 <= n; k += 8) {
    for (size_t l = 0; l < 8; ++l) {
      const float e = a[k + l] - b[k + l];
      acc[l] += e * e;
    }
  }
  float s = ((acc[0] + acc[1]) + (acc[2] + acc[3])) + ((acc[4] + acc[5]) + (acc[6] + acc[7]));
  for (; k < n; ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return s;
}

void ScanFloat(const DescriptorMatrix& q, const DescriptorMatrix& t, RowBest* rows, ColBest* cols) {
  const size_t n = static_cast<size_t>(q.dims());
  for (size_t i = 0; i < q.rows(); ++i) {
    const float* qi = q.float_data().data() + n * i;
    RowBest row;
    for (size_t j = 0; j < t.rows(); ++j) {
      const float d2 = SquaredL2(qi, t.float_data().data() + n * j, n);
      Update(std::bit_cast<uint32_t>(d2), static_cast<uint32_t>(i), static_cast<uint32_t>(j), row,
             cols[j]);
    }
    rows[i] = row;
  }
}

void CheckCompatible(const DescriptorMatrix& query, const DescriptorMatrix& train,
                     const std::string& what) {
  if (query.kind() != train.kind() || query.dims() != train.dims()) {
    throw DataError(what + ": cannot match " + std::string(DescriptorKindName(query.kind())) +
                    " descriptors of " + std::to_string(query.dims()) + " dims against " +
                    std::string(DescriptorKindName(train.kind())) + " descriptors of " +
                    std::to_string(train.dims()) + " dims");
  }
}

// Reusable scratch so that matching against many views allocates once.
struct Scratch {
  std::vector<RowBest> rows;
  std::vector<ColBest> cols;
};

void MatchInto(const DescriptorMatrix& query, const DescriptorMatrix& train,
               const MatchOptions& options, Scratch& scratch, std::vector<Match>& out) {
  out.clear();
  if (query.empty() || train.empty()) return;
  scratch.rows.assign(query.rows(), RowBest{});
  scratch.cols.assign(train.rows(), ColBest{});
  const bool binary = query.is_binary();
  if (binary && query.dims() == 32) {
    internal::Scan32(options.hamming_kernel, query.binary_data().data(), query.rows(), train.binary_data().data(), train.rows(),
           scratch.rows.data(), scratch.cols.data());
  } else if (binary) {
    ScanBinaryAny(query, train, scratch.rows.data(), scratch.cols.data());
  } else {
    ScanFloat(query, train, scratch.rows.data(), scratch.cols.data());
  }
  const bool use_ratio = options.ratio < 1.0 && train.rows() >= 2;
  for (size_t i = 0; i < query.rows(); ++i) {
    const RowBest& r = scratch.rows[i];
    double d1, d2;
    if (binary) {
      if (r.d1 > static_cast<uint32_t>(options.max_hamming_distance)) continue;
      d1 = r.d1;
      d2 = r.d2;
    } else {
      d1 = std::sqrt(static_cast<double>(std::bit_cast<float>(r.d1)));
      d2 = r.d2 == kNone ? 0.0 : std::sqrt(static_cast<double>(std::bit_cast<float>(r.d2)));
    }
    if (use_ratio && !(d1 < options.ratio * d2)) continue;
    if (options.mutual && scratch.cols[r.j1].i != i) continue;
    out.push_back({static_cast<uint32_t>(i), r.j1, static_cast<float>(d1)});
  }
}

}  // namespace

int HammingDistance(std::span<const uint8_t> a, std::span<const uint8_t> b) {
  return static_cast<int>(HammingAny(a.data(), b.data(), std::min(a.size(), b.size())));
}

std::vector<Match> MatchDescriptors(const DescriptorMatrix& query, const DescriptorMatrix& train,
                                    const MatchOptions& options) {
  config::ThrowIfInvalid(options, "match options");
  CheckCompatible(query, train, "descriptor matching");
  Scratch scratch;
  std::vector<Match> out;
  MatchInto(query, train, options, scratch, out);
  return out;
}

std::vector<ViewMatches> MatchAgainstViews(const DescriptorMatrix& query,
                                           std::span<const DescriptorMatrix* const> views,
                                           const MatchOptions& options) {
  config::ThrowIfInvalid(options, "match options");
  for (size_t v = 0; v < views.size(); ++v) {
    CheckCompatible(query, *views[v], "matching against view " + std::to_string(v));
  }
  std::vector<ViewMatches> out(views.size());
  Scratch scratch;
  for (size_t v = 0; v < views.size(); ++v) {
    out[v].view_index = v;
    MatchInto(query, *views[v], options, scratch, out[v].matches);
  }
  return out;
}

std::vector<ViewMatches> MatchAgainstViews(const SphericalView& query,
                                           std::span<const SphericalView> views,
                                           const MatchOptions& options) {
  std::vector<const DescriptorMatrix*> matrices;
  matrices.reserve(views.size());
  for (size_t i = 0; i < views.size(); ++i) {
    // orb and orb_upright rows have the same size but do not compare.
    if (views[i].detector() != query.detector()) {
      throw DataError("matching against view " + std::to_string(i) + ": its features are " +
                      std::string(DetectorKindName(views[i].detector())) + ", the query's " +
                      std::string(DetectorKindName(query.detector())));
    }
    matrices.push_back(&views[i].descriptors());
  }
  return MatchAgainstViews(query.descriptors(), matrices, options);
}

}  // namespace evermap::vision
