#include <numbers>
#include <string>

#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "evermap/vision/features.h"

namespace evermap::vision {

using config::Range;

FeatureOptions FeatureOptions::FromConfig(const config::IniSection& s) {
  FeatureOptions o;
  const std::string detector =
      s.GetChoice("detector", {"orb_upright", "akaze_upright", "sift", "orb"},
                  DetectorKindName(o.detector));
  o.detector = *ParseDetectorKind(detector);
  o.max_features = static_cast<int>(s.GetInt("max_features", o.max_features, Range::Closed(1, 100000)));
  o.bucket_cols = static_cast<int>(s.GetInt("bucket_cols", o.bucket_cols, Range::Closed(1, 256)));
  o.bucket_rows = static_cast<int>(s.GetInt("bucket_rows", o.bucket_rows, Range::Closed(1, 256)));
  o.candidate_factor = s.GetDouble("candidate_factor", o.candidate_factor, Range::Closed(1, 20));
  o.elevation_min_rad = s.GetAngleDeg("elevation_min_deg", -90.0, Range::Closed(-90, 90));
  o.elevation_max_rad = s.GetAngleDeg("elevation_max_deg", 90.0, Range::Closed(-90, 90));
  o.fast_threshold = static_cast<int>(s.GetInt("fast_threshold", o.fast_threshold, Range::Closed(1, 255)));
  o.pyramid_levels = static_cast<int>(s.GetInt("pyramid_levels", o.pyramid_levels, Range::Closed(1, 16)));
  o.pyramid_scale = s.GetDouble("pyramid_scale", o.pyramid_scale, Range::OpenClosed(1, 2));
  o.akaze_threshold = s.GetDouble("akaze_threshold", o.akaze_threshold, Range::Positive());
  o.sift_contrast_threshold =
      s.GetDouble("sift_contrast_threshold", o.sift_contrast_threshold, Range::Positive());
  return o;
}

std::optional<std::string> FeatureOptions::Validate() const {
  constexpr double kHalfPi = std::numbers::pi / 2;
  return config::Validator()
      .CheckRange("max_features", max_features, Range::Closed(1, 100000))
      .CheckRange("bucket_cols", bucket_cols, Range::Closed(1, 256))
      .CheckRange("bucket_rows", bucket_rows, Range::Closed(1, 256))
      .CheckRange("candidate_factor", candidate_factor, Range::Closed(1, 20))
      .CheckRange("elevation_min_rad", elevation_min_rad, Range::Closed(-kHalfPi, kHalfPi))
      .CheckRange("elevation_max_rad", elevation_max_rad, Range::Closed(-kHalfPi, kHalfPi))
      .Check(elevation_min_rad < elevation_max_rad, "elevation_min_rad", elevation_min_rad,
             "must be < elevation_max_rad")
      .CheckRange("fast_threshold", fast_threshold, Range::Closed(1, 255))
      .CheckRange("pyramid_levels", pyramid_levels, Range::Closed(1, 16))
      .CheckRange("pyramid_scale", pyramid_scale, Range::OpenClosed(1, 2))
      .CheckRange("akaze_threshold", akaze_threshold, Range::Positive())
      .CheckRange("sift_contrast_threshold", sift_contrast_threshold, Range::Positive())
      .Error();
}

}  // namespace evermap::vision
