#include "evermap/temporal/temporal_options.h"

#include "evermap/core/ini.h"
#include "evermap/core/options.h"

namespace evermap::temporal {

using config::Range;
using config::Validator;

spectral::NonUniformOptions OctreeOptions::Spectral() const {
  spectral::NonUniformOptions o;
  o.base_period_s = base_period_s;
  o.harmonics = harmonics;
  o.order = max_order;
  o.min_span_periods = min_span_periods;
  return o;
}

OctreeOptions OctreeOptions::FromConfig(const config::IniSection& s) {
  OctreeOptions o;
  o.resolution_m = s.GetDouble("resolution_m", o.resolution_m, Range::Closed(0.01, 10));
  o.max_range_m = s.GetDouble("max_range_m", o.max_range_m, Range::OpenClosed(0, 100));
  o.min_range_m = s.GetDouble("min_range_m", o.min_range_m, Range::Closed(0, 100));
  o.range_image_decimation = static_cast<int>(
      s.GetInt("range_image_decimation", o.range_image_decimation, Range::Closed(1, 64)));
  o.max_order = static_cast<int>(s.GetInt("max_order", o.max_order, Range::Closed(0, 16)));
  o.base_period_s = s.GetDouble("base_period_s", o.base_period_s, Range::Positive());
  o.harmonics = static_cast<int>(
      s.GetInt("harmonics", o.harmonics, Range::Closed(0, spectral::kMaxHarmonics)));
  o.min_span_periods = s.GetDouble("min_span_periods", o.min_span_periods, Range::NonNegative());
  return o;
}

std::optional<std::string> OctreeOptions::Validate() const {
  auto error = Validator()
                   .CheckRange("resolution_m", resolution_m, Range::Closed(0.01, 10))
                   .CheckRange("max_range_m", max_range_m, Range::OpenClosed(0, 100))
                   .CheckRange("min_range_m", min_range_m, Range::Closed(0, 100))
                   .Check(min_range_m < max_range_m, "min_range_m", min_range_m, "must be < max_range_m")
                   .CheckRange("range_image_decimation", range_image_decimation, Range::Closed(1, 64))
                   .CheckRange("max_order", max_order, Range::Closed(0, 16))
                   .Check(harmonics > 0, "harmonics", harmonics, "must be > 0 (cells need candidates)")
                   .Error();
  if (error) return error;
  return Spectral().Validate();
}

RegistrationOptions RegistrationOptions::FromConfig(const config::IniSection& s) {
  RegistrationOptions o;
  o.icp = s.GetBool("icp", o.icp);
  o.place_radius_m = s.GetDouble("place_radius_m", o.place_radius_m, Range::Positive());
  o.reference_voxel_m = s.GetDouble("reference_voxel_m", o.reference_voxel_m, Range::Closed(0.005, 1));
  o.icp_points = static_cast<int>(s.GetInt("icp_points", o.icp_points, Range::Closed(10, 100000)));
  o.max_iterations = static_cast<int>(s.GetInt("max_iterations", o.max_iterations, Range::Closed(1, 1000)));
  o.max_correspondence_m = s.GetDouble("max_correspondence_m", o.max_correspondence_m, Range::Positive());
  o.min_correspondence_m = s.GetDouble("min_correspondence_m", o.min_correspondence_m, Range::Positive());
  o.max_correction_m = s.GetDouble("max_correction_m", o.max_correction_m, Range::Positive());
  o.max_correction_deg = s.GetDouble("max_correction_deg", o.max_correction_deg, Range::OpenClosed(0, 180));
  o.min_inlier_fraction = s.GetDouble("min_inlier_fraction", o.min_inlier_fraction, Range::Closed(0, 1));
  return o;
}

std::optional<std::string> RegistrationOptions::Validate() const {
  return Validator()
      .CheckRange("place_radius_m", place_radius_m, Range::Positive())
      .CheckRange("reference_voxel_m", reference_voxel_m, Range::Closed(0.005, 1))
      .CheckRange("icp_points", icp_points, Range::Closed(10, 100000))
      .CheckRange("max_iterations", max_iterations, Range::Closed(1, 1000))
      .CheckRange("min_correspondence_m", min_correspondence_m, Range::Positive())
      .Check(min_correspondence_m <= max_correspondence_m, "min_correspondence_m", min_correspondence_m,
             "must be <= max_correspondence_m")
      .CheckRange("max_correction_m", max_correction_m, Range::Positive())
      .CheckRange("max_correction_deg", max_correction_deg, Range::OpenClosed(0, 180))
      .CheckRange("min_inlier_fraction", min_inlier_fraction, Range::Closed(0, 1))
      .Error();
}

LocalisationOptions LocalisationOptions::FromConfig(const config::IniSection& s) {
  LocalisationOptions o;
  o.min_common_cells = static_cast<int>(s.GetInt("min_common_cells", o.min_common_cells, Range::Closed(1, 1e9)));
  o.occupied_threshold = s.GetDouble("occupied_threshold", o.occupied_threshold, Range::Open(0, 1));
  o.max_offset_m = s.GetDouble("max_offset_m", o.max_offset_m, Range::Positive());
  o.max_offset_deg = s.GetDouble("max_offset_deg", o.max_offset_deg, Range::OpenClosed(0, 180));
  return o;
}

std::optional<std::string> LocalisationOptions::Validate() const {
  return Validator()
      .CheckRange("min_common_cells", min_common_cells, Range::Closed(1, 1e9))
      .CheckRange("occupied_threshold", occupied_threshold, Range::Open(0, 1))
      .CheckRange("max_offset_m", max_offset_m, Range::Positive())
      .CheckRange("max_offset_deg", max_offset_deg, Range::OpenClosed(0, 180))
      .Error();
}

}  // namespace evermap::temporal
