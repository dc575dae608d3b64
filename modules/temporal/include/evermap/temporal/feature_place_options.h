// Options of the spectral feature places (feature_place.h,
// feature_place_map.h), one struct per component, read strictly from
// ini/places_features.ini:
//   [places_model]       FeaturePlaceOptions      (timelines, models, memory bound)
//   [places_prediction]  FeaturePredictionOptions (which features a place predicts)
//   [places_matching]    vision::MatchOptions     (descriptor matching, matching.h)
//   [places_pose]        vision::RelativePoseOptions (epipolar filter, relative_pose.h)
//   [places_image_features] vision::PinholeFeatureOptions (RGB image features)
#pragma once

#include <optional>
#include <string>

#include "evermap/spectral/nonuniform_model.h"
#include "evermap/vision/matching.h"
#include "evermap/vision/pinhole_features.h"
#include "evermap/vision/relative_pose.h"

namespace evermap::config {
class IniFile;
class IniSection;
}

namespace evermap::temporal {

struct FeaturePlaceOptions {
  int max_order = 4;                // components kept per feature; orders 0..max selectable
  double base_period_s = 604800.0;  // FreMEn candidates T/1..T/K (one week ...
  int harmonics = 84;               // ... down to 2 hours)
  double min_span_periods = 1.5;    // a period needs this many periods of observations
  // A feature that joins F_l at the place's k-th observation was absent at
  // the k−1 earlier ones (the paper's reading): they count as 0 samples of
  // its timeline. false: they are gaps (the model sees it only from joining).
  bool absent_before_joining = true;
  // Memory bound (feature_place.h, "Memory"):
  int max_features = 5000;             // per place; beyond it the least seen go
  double prune_single_after_days = 2;  // seen once and not again for this long: dropped (0: never)
  int merge_hamming = 24;              // near-duplicate: descriptor within this many bits ...
  double merge_angle_rad = 0.017453292519943295;  // ... and bearing within this (key merge_angle_deg)

  // The spectral module's options of every feature model.
  spectral::NonUniformOptions Spectral() const;

  // Keys: max_order, base_period_s, harmonics, min_span_periods,
  // absent_before_joining, max_features, prune_single_after_days,
  // merge_hamming, merge_angle_deg; all optional.
  static FeaturePlaceOptions FromConfig(const config::IniSection& section);
  std::optional<std::string> Validate() const;
};

enum class PredictionRule {
  kThreshold,  // every feature with p(t) >= threshold
  kTopK,       // the k features with the highest p(t)
};

// The default is top_k with k = 500, the size of one image's feature set
// ([places_image_features] max_features): every place offers the matcher as
// many features as the query brings, whatever their absolute probabilities.
// The threshold rule depends on those: a feature re-verified in fewer than
// half of its place's observations (lit half the day, a near-duplicate taking
// its matches) has a mean visibility below 0.5, so at p >= 0.5 the static map
// predicts almost nothing (Table I, README: 88 % error at every order).
struct FeaturePredictionOptions {
  PredictionRule rule = PredictionRule::kTopK;  // key rule = threshold | top_k
  double threshold = 0.5;  // in (0, 1]; for rule threshold
  int top_k = 500;         // features per place for rule top_k

  // Keys: rule, threshold, top_k; all optional.
  static FeaturePredictionOptions FromConfig(const config::IniSection& section);
  std::optional<std::string> Validate() const;
};

// Everything a feature place map needs, as one value.
struct FeaturePlaceConfig {
  FeaturePlaceOptions model;
  FeaturePredictionOptions prediction;
  vision::MatchOptions matching;
  vision::RelativePoseOptions pose;
  vision::PinholeFeatureOptions image_features;

  // Reads and validates the five sections above (each optional: a missing
  // section keeps the defaults). ConfigError naming file, section and key;
  // keys not listed are errors (strict reading) only for these sections -
  // call ini.ExpectAllConsumed() when the file holds nothing else.
  static FeaturePlaceConfig FromIni(const config::IniFile& ini);
  std::optional<std::string> Validate() const;
};

}  // namespace evermap::temporal
