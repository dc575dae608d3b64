// Fast yaw-only rotation between two panoramas from matched features: a
// voting scheme over the circular histogram of azimuth differences.
//
// For a pure yaw psi of the query camera relative to the reference camera
// (counter-clockwise positive, architecture.md frames), every scene point
// seen at azimuth phi_ref in the reference is seen at phi_query = phi_ref -
// psi in the query (the scene moves to the right in the image, see
// equirect_camera.h). So each correct match votes for
//     d = wrap(phi_ref - phi_query) = psi.
// Translation and mismatches spread votes; the correct ones pile up.
//
// Steps:
//  1. Histogram the d of all matches into `bins` equal circular bins.
//  2. Score each bin as itself plus its two neighbours (circular), so a peak
//     straddling a bin edge is not split; the best-scoring bin wins.
//  3. Refine: start from the circular mean of the votes in the winning bin
//     and its neighbours, then `refine_iterations` times take the votes within
//     `inlier_tolerance_rad` of the estimate and replace it by their circular
//     mean (atan2 of summed sines and cosines).
//  4. Refuse rather than guess: no estimate when there are fewer than
//     `min_matches` matches, fewer than `min_inliers` final inliers, or when
//     the best score elsewhere (bins at least 3 away from the winner) is more
//     than 1 / min_peak_ratio of the winner's (an ambiguous, e.g. periodic,
//     scene).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "evermap/vision/matching.h"
#include "evermap/vision/spherical_view.h"

namespace evermap::config {
class IniSection;
}

namespace evermap::vision {

struct YawHistogramOptions {
  int bins = 72;                          // 5 deg bins
  int min_matches = 10;                   // fewer matches: kTooFewMatches
  int min_inliers = 8;                    // fewer inliers: kTooFewInliers
  double min_peak_ratio = 1.5;            // winner / runner-up score; below: kAmbiguous
  double inlier_tolerance_rad = 0.0436;   // 2.5 deg (key inlier_tolerance_deg)
  int refine_iterations = 3;

  // Keys: bins, min_matches, min_inliers, min_peak_ratio,
  // inlier_tolerance_deg, refine_iterations; all optional.
  static YawHistogramOptions FromConfig(const config::IniSection& section);
  std::optional<std::string> Validate() const;
};

enum class YawStatus {
  kOk,
  kTooFewMatches,  // not enough matches to vote (e.g. no features, blank image)
  kTooFewInliers,  // no peak with enough support
  kAmbiguous,      // a second, separate peak almost as strong
};
std::string_view YawStatusName(YawStatus status);

struct YawEstimate {
  YawStatus status = YawStatus::kTooFewMatches;
  // Yaw of the query camera relative to the reference, radians in [-pi, pi),
  // counter-clockwise positive. Only set when status == kOk.
  std::optional<double> yaw_rad;
  int matches = 0;           // votes cast
  int inliers = 0;           // votes within tolerance of the final estimate
  double peak_ratio = 0.0;   // winner score / runner-up score (inf if none)
  bool ok() const { return status == YawStatus::kOk; }
};

// From azimuth differences d_k = phi_ref - phi_query (radians, any range).
YawEstimate EstimateYawFromAzimuthDifferences(std::span<const double> differences_rad,
                                              const YawHistogramOptions& options);

// From matches as returned by MatchDescriptors(query.descriptors(),
// reference.descriptors(), ...): Match::query indexes `query`, Match::train
// indexes `reference`. Indices out of range are a programming error (asserted).
YawEstimate EstimateYaw(const SphericalView& reference, const SphericalView& query,
                        std::span<const Match> matches, const YawHistogramOptions& options);

}  // namespace evermap::vision
