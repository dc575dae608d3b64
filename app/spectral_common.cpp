#include "spectral_common.h"

#include <cmath>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "evermap/core/options_file.h"
#include "evermap/spectral/model_scoring.h"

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

}  // namespace

SpectralOptions LoadSpectralOptions(const std::string& ini_path) {
  SpectralOptions options;
  config::OptionsFile(ini_path)
      .Read("spectral_uniform", options.uniform)
      .Read("spectral_nonuniform", options.nonuniform)
      .Finish();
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
  model.Add(spectral::KnownSamples(timeline));  // unknown samples are gaps
  return model;
}

}  // namespace evermap::app
