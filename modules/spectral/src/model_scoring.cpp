#include "evermap/spectral/model_scoring.h"

#include <cmath>
#include <variant>

namespace evermap::spectral {

double Estimate(const Model& model, double t_s) {
  return std::visit([t_s](const auto& m) { return m.Estimate(t_s); }, model);
}

std::vector<TimedSample> KnownSamples(const Timeline& timeline) {
  std::vector<TimedSample> samples;
  samples.reserve(timeline.size());
  for (size_t i = 0; i < timeline.size(); ++i) {
    if (!std::isnan(timeline.values[i])) samples.push_back({timeline.times_s[i], timeline.values[i]});
  }
  return samples;
}

SampleErrors Score(const Model& model, std::span<const TimedSample> samples) {
  return EvaluatePredictor(samples, [&model](double t) { return Estimate(model, t); });
}

uint64_t OutlierCount(const Model& model, const Timeline& train) {
  if (const auto* u = std::get_if<UniformModel>(&model)) return u->outliers().size();
  return Score(model, KnownSamples(train)).mismatches;
}

}  // namespace evermap::spectral
