#include "spectral_common.h"

#include <charconv>
#include <cmath>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/options.h"

namespace evermap::app {
namespace {

std::vector<spectral::SampleState> BinarySamples(const spectral::Timeline& tl) {
  std::vector<spectral::SampleState> samples;
  samples.reserve(tl.size());
  for (double v : tl.values) {
    if (std::isnan(v)) {
      samples.push_back(spectral::SampleState::kUnknown);
    } else if (v == 0.0 || v == 1.0) {
      samples.push_back(v == 1.0 ? spectral::SampleState::kOne : spectral::SampleState::kZero);
    } else {
      throw UsageError("the uniform model stores binary states losslessly; this timeline holds "
                       "probabilities: use --kind nonuniform");
    }
  }
  return samples;
}

int ParseInt(const std::string& text, const std::string& whole) {
  int v = 0;
  auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || p != text.data() + text.size() || v < 0 || v > 4096) {
    throw UsageError("invalid --orders \"" + whole + "\": expected e.g. 0-5, 0..5, 2 or 0,2,4");
  }
  return v;
}

}  // namespace

SpectralOptions LoadSpectralOptions(const std::string& ini_path) {
  SpectralOptions options;
  if (ini_path.empty()) return options;
  const config::IniFile ini = config::IniFile::Load(ini_path);
  if (auto s = ini.OptionalSection("spectral_uniform")) {
    options.uniform = config::LoadOptions<spectral::UniformOptions>(*s);
  }
  if (auto s = ini.OptionalSection("spectral_nonuniform")) {
    options.nonuniform = config::LoadOptions<spectral::NonUniformOptions>(*s);
  }
  ini.ExpectAllConsumed();
  return options;
}

spectral::Model FitModel(const std::string& kind, const spectral::Timeline& timeline,
                         const SpectralOptions& options, int order) {
  if (kind == "uniform") {
    if (!timeline.sample_period_s) {
      throw UsageError("the uniform model needs samples on a regular grid: give "
                       "--sample-period for a one-state-per-line file, or use --kind nonuniform");
    }
    spectral::UniformOptions o = options.uniform;
    o.order = order;
    return spectral::UniformModel::Fit(timeline.t0_s, *timeline.sample_period_s,
                                       BinarySamples(timeline), o);
  }
  spectral::NonUniformOptions o = options.nonuniform;
  o.order = order;
  spectral::NonUniformModel model(o, timeline.t0_s);
  model.Add(KnownSamples(timeline));  // unknown samples are gaps
  return model;
}

double Estimate(const spectral::Model& model, double t_s) {
  return std::visit([t_s](const auto& m) { return m.Estimate(t_s); }, model);
}

size_t ModelBytes(const spectral::Model& model) { return spectral::EncodeModel(model).size(); }

std::vector<spectral::TimedSample> KnownSamples(const spectral::Timeline& timeline) {
  std::vector<spectral::TimedSample> samples;
  samples.reserve(timeline.size());
  for (size_t i = 0; i < timeline.size(); ++i) {
    if (!std::isnan(timeline.values[i])) samples.push_back({timeline.times_s[i], timeline.values[i]});
  }
  return samples;
}

spectral::SampleErrors Score(const spectral::Model& model,
                             std::span<const spectral::TimedSample> samples) {
  return spectral::EvaluatePredictor(samples, [&model](double t) { return Estimate(model, t); });
}

size_t OutlierCount(const spectral::Model& model, const spectral::Timeline& train) {
  if (const auto* u = std::get_if<spectral::UniformModel>(&model)) return u->outliers().size();
  return Score(model, KnownSamples(train)).mismatches;
}

std::vector<int> ParseOrders(const std::string& text) {
  std::vector<int> orders;
  size_t dash = text.find('-');
  size_t sep = 1;
  if (const size_t dots = text.find(".."); dots != std::string::npos) {
    dash = dots;
    sep = 2;
  }
  if (dash != std::string::npos) {
    const int lo = ParseInt(text.substr(0, dash), text);
    const int hi = ParseInt(text.substr(dash + sep), text);
    if (hi < lo) throw UsageError("invalid --orders \"" + text + "\": empty range");
    for (int o = lo; o <= hi; ++o) orders.push_back(o);
    return orders;
  }
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t comma = text.find(',', pos);
    if (comma == std::string::npos) comma = text.size();
    orders.push_back(ParseInt(text.substr(pos, comma - pos), text));
    pos = comma + 1;
  }
  return orders;
}

}  // namespace evermap::app
