#include "evermap/temporal/temporal_options.h"

#include "evermap/core/ini.h"
#include "evermap/core/option_table.h"
#include "evermap/core/options.h"

namespace evermap::temporal {

using config::Range;

spectral::NonUniformOptions SpectralModelOptions(double base_period_s, int harmonics, int order,
                                                 double min_span_periods) {
  spectral::NonUniformOptions o;
  o.base_period_s = base_period_s;
  o.harmonics = harmonics;
  o.order = order;
  o.min_span_periods = min_span_periods;
  return o;
}

spectral::NonUniformOptions OctreeOptions::Spectral() const {
  return SpectralModelOptions(base_period_s, harmonics, max_order, min_span_periods);
}

namespace {

using config::Flag;
using config::Integer;
using config::Number;
using config::OptionTable;

const OptionTable<OctreeOptions>& OctreeTable() {
  using O = OctreeOptions;
  static const OptionTable<O> table = {
      Number("resolution_m", &O::resolution_m, Range::Closed(0.01, 10)),
      Number("max_range_m", &O::max_range_m, Range::OpenClosed(0, 100)),
      Number("min_range_m", &O::min_range_m, Range::Closed(0, 100)),
      Integer("range_image_decimation", &O::range_image_decimation, Range::Closed(1, 64)),
      Integer("max_order", &O::max_order, Range::Closed(0, 16)),
      Number("base_period_s", &O::base_period_s, Range::Positive()),
      Integer("harmonics", &O::harmonics, Range::Closed(0, spectral::kMaxHarmonics)),
      Number("min_span_periods", &O::min_span_periods, Range::NonNegative()),
  };
  return table;
}

const OptionTable<RegistrationOptions>& RegistrationTable() {
  using O = RegistrationOptions;
  static const OptionTable<O> table = {
      Flag("icp", &O::icp),
      Number("place_radius_m", &O::place_radius_m, Range::Positive()),
      Number("reference_voxel_m", &O::reference_voxel_m, Range::Closed(0.005, 1)),
      Integer("icp_points", &O::icp_points, Range::Closed(10, 100000)),
      Integer("max_iterations", &O::max_iterations, Range::Closed(1, 1000)),
      Number("max_correspondence_m", &O::max_correspondence_m, Range::Positive()),
      Number("min_correspondence_m", &O::min_correspondence_m, Range::Positive()),
      Number("max_correction_m", &O::max_correction_m, Range::Positive()),
      Number("max_correction_deg", &O::max_correction_deg, Range::OpenClosed(0, 180)),
      Number("min_inlier_fraction", &O::min_inlier_fraction, Range::Closed(0, 1)),
  };
  return table;
}

const OptionTable<LocalisationOptions>& LocalisationTable() {
  using O = LocalisationOptions;
  static const OptionTable<O> table = {
      Integer("min_common_cells", &O::min_common_cells, Range::Closed(1, 1e9)),
      config::Choice("score", &O::score,
                     {{"hamming", PlaceScoreRule::kHamming}, {"log_likelihood", PlaceScoreRule::kLogLikelihood}}),
      Number("occupied_threshold", &O::occupied_threshold, Range::Open(0, 1)),
      Number("likelihood_floor", &O::likelihood_floor, Range::Open(0, 0.5)),
      Number("max_offset_m", &O::max_offset_m, Range::Positive()),
      Number("max_offset_deg", &O::max_offset_deg, Range::OpenClosed(0, 180)),
  };
  return table;
}

}  // namespace

OctreeOptions OctreeOptions::FromConfig(const config::IniSection& s) {
  return config::ReadOptions(s, OctreeTable());
}

std::optional<std::string> OctreeOptions::Validate() const {
  auto error = config::ValidateOptions(*this, OctreeTable())
                   .Check(min_range_m < max_range_m, "min_range_m", min_range_m, "must be < max_range_m")
                   .Check(harmonics > 0, "harmonics", harmonics, "must be > 0 (cells need candidates)")
                   .Error();
  if (error) return error;
  return Spectral().Validate();
}

RegistrationOptions RegistrationOptions::FromConfig(const config::IniSection& s) {
  return config::ReadOptions(s, RegistrationTable());
}

std::optional<std::string> RegistrationOptions::Validate() const {
  return config::ValidateOptions(*this, RegistrationTable())
      .Check(min_correspondence_m <= max_correspondence_m, "min_correspondence_m", min_correspondence_m,
             "must be <= max_correspondence_m")
      .Error();
}

LocalisationOptions LocalisationOptions::FromConfig(const config::IniSection& s) {
  return config::ReadOptions(s, LocalisationTable());
}

std::optional<std::string> LocalisationOptions::Validate() const {
  return config::ValidateOptions(*this, LocalisationTable()).Error();
}

}  // namespace evermap::temporal
