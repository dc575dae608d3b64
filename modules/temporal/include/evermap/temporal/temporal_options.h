// Options of the temporal map's components, one struct each, read strictly
// from ini/temporal.ini:
//   [temporal_octree]        OctreeOptions        (cells and their models)
//   [temporal_registration]  RegistrationOptions  (place assignment and ICP)
//   [temporal_localisation]  LocalisationOptions  (Hamming place recognition)
#pragma once

#include <optional>
#include <string>

#include "evermap/spectral/nonuniform_model.h"

namespace evermap::config {
class IniSection;
}

namespace evermap::temporal {

// The non-uniform FreMEn options of a temporal model (cells, feature
// visibilities): candidate periods base_period_s / 1..harmonics, `order`
// components, periods used once the data spans min_span_periods of them.
spectral::NonUniformOptions SpectralModelOptions(double base_period_s, int harmonics, int order,
                                                 double min_span_periods);

struct OctreeOptions {
  // Cell edge. The paper's 1 m leaves a 58 deg / 5 m RGB-D camera 8-100
  // cells per place (localisation fails 61-69 % of the time in the simulated
  // office); 0.25 m fails 5-13 %, 0.05 m works too.
  double resolution_m = 0.25;
  double max_range_m = 5.0;       // longer returns mark free space up to here only
  double min_range_m = 0.1;       // closer returns are dropped (sensor noise, robot body)
  int range_image_decimation = 4; // RGB-D: keep every n-th pixel per axis (when no stored cloud)
  int max_order = 4;              // spectral components kept per cell (orders 0..max selectable)
  double base_period_s = 604800.0;  // FreMEn candidates T/1..T/K
  int harmonics = 84;
  double min_span_periods = 1.5;

  // The spectral module's options of every cell model.
  spectral::NonUniformOptions Spectral() const;

  // Keys: resolution_m, max_range_m, min_range_m, range_image_decimation,
  // max_order, base_period_s, harmonics, min_span_periods.
  static OctreeOptions FromConfig(const config::IniSection& section);
  std::optional<std::string> Validate() const;
};

struct RegistrationOptions {
  bool icp = true;                   // false: trust odometry
  double place_radius_m = 1.5;       // a frame belongs to the nearest place within this
  double reference_voxel_m = 0.05;   // downsampling of a place's reference cloud
  int icp_points = 600;              // source points used by ICP (evenly subsampled)
  int max_iterations = 40;
  double max_correspondence_m = 0.5; // first iteration
  double min_correspondence_m = 0.08;  // reached by shrinking 20 % per iteration
  double max_correction_m = 0.8;     // larger ICP corrections are rejected
  double max_correction_deg = 25.0;
  double min_inlier_fraction = 0.3;  // of the source points, at the final distance

  // Keys: icp, place_radius_m, reference_voxel_m, icp_points, max_iterations,
  // max_correspondence_m, min_correspondence_m, max_correction_m,
  // max_correction_deg, min_inlier_fraction.
  static RegistrationOptions FromConfig(const config::IniSection& section);
  std::optional<std::string> Validate() const;
};

// How a place's predicted occupancy is compared with the observed cells
// (localisation.h explains both).
enum class PlaceScoreRule {
  kHamming,        // the paper's: normalised Hamming distance to s'(t) = p(t) >= threshold
  kLogLikelihood,  // log-likelihood ratio of the observation under p(t) against p = 1/2
};

struct LocalisationOptions {
  int min_common_cells = 20;  // fewer cells observed by both: the place cannot match
  PlaceScoreRule score = PlaceScoreRule::kLogLikelihood;
  double occupied_threshold = 0.5;  // hamming: s'(t) = p(t) >= this
  // log_likelihood: p(t) is clamped to [floor, 1 - floor], the chance that a
  // cell is observed against a perfect prediction (registration and cell
  // quantisation; correctly placed frames of the simulated office disagree
  // with their place's map in 1-9 % of their cells). Keeps one such cell
  // from vetoing a place.
  double likelihood_floor = 0.05;
  // The robot stands near one of the places: an ICP alignment to a place
  // that needs a larger correction than this is rejected (the frame is then
  // compared at the place pose itself).
  double max_offset_m = 0.4;
  double max_offset_deg = 10.0;

  // Keys: min_common_cells, score (hamming | log_likelihood),
  // occupied_threshold, likelihood_floor, max_offset_m, max_offset_deg.
  static LocalisationOptions FromConfig(const config::IniSection& section);
  std::optional<std::string> Validate() const;
};

}  // namespace evermap::temporal
