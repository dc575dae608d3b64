#include "evermap/vision/yaw_histogram.h"

#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "evermap/core/ini.h"
#include "evermap/core/option_table.h"
#include "evermap/core/options.h"
#include "evermap/vision/angles.h"

namespace evermap::vision {

using config::Range;

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}  // namespace

namespace {
const config::OptionTable<YawHistogramOptions>& YawTable() {
  using O = YawHistogramOptions;
  static const config::OptionTable<O> table = {
      config::Integer("bins", &O::bins, Range::Closed(8, 3600)),
      config::Integer("min_matches", &O::min_matches, Range::AtLeast(1)),
      config::Integer("min_inliers", &O::min_inliers, Range::AtLeast(1)),
      config::Number("min_peak_ratio", &O::min_peak_ratio, Range::AtLeast(1)),
      config::Angle("inlier_tolerance_deg", &O::inlier_tolerance_rad, Range::Open(0, 90)),
      config::Integer("refine_iterations", &O::refine_iterations, Range::Closed(0, 100)),
  };
  return table;
}
}  // namespace

YawHistogramOptions YawHistogramOptions::FromConfig(const config::IniSection& s) {
  return config::ReadOptions(s, YawTable());
}

std::optional<std::string> YawHistogramOptions::Validate() const {
  return config::ValidateOptions(*this, YawTable())
      .Check(min_inliers <= min_matches, "min_inliers", min_inliers, "must be <= min_matches")
      .Error();
}

std::string_view YawStatusName(YawStatus status) {
  switch (status) {
    case YawStatus::kOk:
      return "ok";
    case YawStatus::kTooFewMatches:
      return "too few matches";
    case YawStatus::kTooFewInliers:
      return "too few inliers";
    case YawStatus::kAmbiguous:
      return "ambiguous";
  }
  return "unknown";
}

YawEstimate EstimateYawFromAzimuthDifferences(std::span<const double> differences_rad,
                                              const YawHistogramOptions& options) {
  config::ThrowIfInvalid(options, "yaw histogram options");
  YawEstimate result;
  result.matches = static_cast<int>(differences_rad.size());
  if (result.matches < options.min_matches) {
    result.status = YawStatus::kTooFewMatches;
    return result;
  }
  const int nb = options.bins;
  std::vector<double> d(differences_rad.size());
  std::vector<int> bin_of(d.size());
  std::vector<int> hist(static_cast<size_t>(nb), 0);
  for (size_t k = 0; k < d.size(); ++k) {
    d[k] = WrapToPi(differences_rad[k]);
    const int b = std::min(nb - 1, static_cast<int>((d[k] + kPi) / kTwoPi * nb));
    bin_of[k] = b;
    ++hist[static_cast<size_t>(b)];
  }
  auto at = [&](int b) { return hist[static_cast<size_t>(((b % nb) + nb) % nb)]; };
  int best_bin = 0, best_score = -1;
  for (int b = 0; b < nb; ++b) {
    const int score = at(b - 1) + at(b) + at(b + 1);
    if (score > best_score) {
      best_score = score;
      best_bin = b;
    }
  }
  int runner_up = 0;
  for (int b = 0; b < nb; ++b) {
    const int sep = std::min((b - best_bin + nb) % nb, (best_bin - b + nb) % nb);
    if (sep >= 3) runner_up = std::max(runner_up, at(b - 1) + at(b) + at(b + 1));
  }
  result.peak_ratio = runner_up == 0 ? std::numeric_limits<double>::infinity()
                                     : static_cast<double>(best_score) / runner_up;

  // Initial estimate: circular mean of the winning bin and its neighbours.
  double s = 0, c = 0;
  for (size_t k = 0; k < d.size(); ++k) {
    const int sep = std::min((bin_of[k] - best_bin + nb) % nb, (best_bin - bin_of[k] + nb) % nb);
    if (sep <= 1) {
      s += std::sin(d[k]);
      c += std::cos(d[k]);
    }
  }
  double estimate = std::atan2(s, c);
  int inliers = 0;
  for (int it = 0; it <= options.refine_iterations; ++it) {
    s = c = 0;
    inliers = 0;
    for (double dk : d) {
      if (std::abs(WrapToPi(dk - estimate)) <= options.inlier_tolerance_rad) {
        s += std::sin(dk);
        c += std::cos(dk);
        ++inliers;
      }
    }
    if (inliers == 0 || it == options.refine_iterations) break;
    estimate = std::atan2(s, c);
  }
  result.inliers = inliers;
  if (inliers < options.min_inliers) {
    result.status = YawStatus::kTooFewInliers;
    return result;
  }
  if (result.peak_ratio < options.min_peak_ratio) {
    result.status = YawStatus::kAmbiguous;
    return result;
  }
  result.status = YawStatus::kOk;
  result.yaw_rad = WrapToPi(estimate);
  return result;
}

YawEstimate EstimateYaw(const SphericalView& reference, const SphericalView& query,
                        std::span<const Match> matches, const YawHistogramOptions& options) {
  std::vector<double> differences;
  differences.reserve(matches.size());
  for (const Match& m : matches) {
    assert(m.query < query.size() && m.train < reference.size());
    differences.push_back(reference.Azimuth(m.train) - query.Azimuth(m.query));
  }
  return EstimateYawFromAzimuthDifferences(differences, options);
}

}  // namespace evermap::vision
