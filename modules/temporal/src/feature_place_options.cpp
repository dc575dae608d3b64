#include "evermap/temporal/feature_place_options.h"

#include "evermap/core/ini.h"
#include "evermap/core/option_table.h"
#include "evermap/core/options.h"
#include "evermap/temporal/temporal_options.h"

namespace evermap::temporal {

using config::Range;

spectral::NonUniformOptions FeaturePlaceOptions::Spectral() const {
  return SpectralModelOptions(base_period_s, harmonics, max_order, min_span_periods);
}

namespace {

const config::OptionTable<FeaturePlaceOptions>& ModelTable() {
  using O = FeaturePlaceOptions;
  static const config::OptionTable<O> table = {
      config::Integer("max_order", &O::max_order, Range::Closed(0, 16)),
      config::Number("base_period_s", &O::base_period_s, Range::Positive()),
      config::Integer("harmonics", &O::harmonics, Range::Closed(1, spectral::kMaxHarmonics)),
      config::Number("min_span_periods", &O::min_span_periods, Range::NonNegative()),
      config::Flag("absent_before_joining", &O::absent_before_joining),
      config::Integer("max_features", &O::max_features, Range::Closed(1, 1000000)),
      config::Number("prune_single_after_days", &O::prune_single_after_days, Range::Closed(0, 3650)),
      config::Integer("merge_hamming", &O::merge_hamming, Range::Closed(0, 256)),
      config::Angle("merge_angle_deg", &O::merge_angle_rad, Range::Closed(0, 30)),
  };
  return table;
}

const config::OptionTable<FeaturePredictionOptions>& PredictionTable() {
  using O = FeaturePredictionOptions;
  static const config::OptionTable<O> table = {
      config::Choice("rule", &O::rule,
                     {{"threshold", PredictionRule::kThreshold}, {"top_k", PredictionRule::kTopK}}),
      config::Number("threshold", &O::threshold, Range::OpenClosed(0, 1)),
      config::Integer("top_k", &O::top_k, Range::Closed(1, 1000000)),
  };
  return table;
}

template <class Options>
Options SectionOrDefault(const config::IniFile& ini, const std::string& name) {
  if (auto s = ini.OptionalSection(name)) return config::LoadOptions<Options>(*s);
  return Options{};
}

}  // namespace

FeaturePlaceOptions FeaturePlaceOptions::FromConfig(const config::IniSection& s) {
  return config::ReadOptions(s, ModelTable());
}

std::optional<std::string> FeaturePlaceOptions::Validate() const {
  if (auto error = config::ValidateOptions(*this, ModelTable()).Error()) return error;
  return Spectral().Validate();
}

FeaturePredictionOptions FeaturePredictionOptions::FromConfig(const config::IniSection& s) {
  return config::ReadOptions(s, PredictionTable());
}

std::optional<std::string> FeaturePredictionOptions::Validate() const {
  return config::ValidateOptions(*this, PredictionTable()).Error();
}

FeaturePlaceConfig FeaturePlaceConfig::FromIni(const config::IniFile& ini) {
  FeaturePlaceConfig c;
  c.model = SectionOrDefault<FeaturePlaceOptions>(ini, "places_model");
  c.prediction = SectionOrDefault<FeaturePredictionOptions>(ini, "places_prediction");
  c.matching = SectionOrDefault<vision::MatchOptions>(ini, "places_matching");
  c.pose = SectionOrDefault<vision::RelativePoseOptions>(ini, "places_pose");
  c.image_features = SectionOrDefault<vision::PinholeFeatureOptions>(ini, "places_image_features");
  return c;
}

std::optional<std::string> FeaturePlaceConfig::Validate() const {
  if (auto e = model.Validate()) return "places_model: " + *e;
  if (auto e = prediction.Validate()) return "places_prediction: " + *e;
  if (auto e = matching.Validate()) return "places_matching: " + *e;
  if (auto e = pose.Validate()) return "places_pose: " + *e;
  if (auto e = image_features.Validate()) return "places_image_features: " + *e;
  return std::nullopt;
}

}  // namespace evermap::temporal
