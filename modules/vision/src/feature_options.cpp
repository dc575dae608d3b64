#include <string>

#include "evermap/core/ini.h"
#include "evermap/core/option_table.h"
#include "evermap/core/options.h"
#include "evermap/vision/features.h"

namespace evermap::vision {

using config::Range;

namespace {
const config::OptionTable<FeatureOptions>& FeatureTable() {
  using O = FeatureOptions;
  static const config::OptionTable<O> table = {
      config::Choice("detector", &O::detector,
                     {{"orb_upright", DetectorKind::kOrbUpright},
                      {"akaze_upright", DetectorKind::kAkazeUpright},
                      {"sift", DetectorKind::kSift},
                      {"orb", DetectorKind::kOrb}}),
      config::Integer("max_features", &O::max_features, Range::Closed(1, 100000)),
      config::Integer("bucket_cols", &O::bucket_cols, Range::Closed(1, 256)),
      config::Integer("bucket_rows", &O::bucket_rows, Range::Closed(1, 256)),
      config::Number("candidate_factor", &O::candidate_factor, Range::Closed(1, 20)),
      config::Angle("elevation_min_deg", &O::elevation_min_rad, Range::Closed(-90, 90)),
      config::Angle("elevation_max_deg", &O::elevation_max_rad, Range::Closed(-90, 90)),
      config::Integer("fast_threshold", &O::fast_threshold, Range::Closed(1, 255)),
      config::Integer("pyramid_levels", &O::pyramid_levels, Range::Closed(1, 16)),
      config::Number("pyramid_scale", &O::pyramid_scale, Range::OpenClosed(1, 2)),
      config::Number("akaze_threshold", &O::akaze_threshold, Range::Positive()),
      config::Number("sift_contrast_threshold", &O::sift_contrast_threshold, Range::Positive()),
  };
  return table;
}
}  // namespace

FeatureOptions FeatureOptions::FromConfig(const config::IniSection& s) {
  return config::ReadOptions(s, FeatureTable());
}

std::optional<std::string> FeatureOptions::Validate() const {
  return config::ValidateOptions(*this, FeatureTable())
      .Check(elevation_min_rad < elevation_max_rad, "elevation_min_rad", elevation_min_rad,
             "must be < elevation_max_rad")
      .Error();
}

}  // namespace evermap::vision
