// Shared wiring of the `evermap spectral ...` commands: reading timelines,
// options and fitting the chosen model kind.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "evermap/spectral/model_file.h"
#include "evermap/spectral/order_selection.h"
#include "evermap/spectral/timeline.h"

namespace evermap::app {

struct SpectralOptions {
  spectral::UniformOptions uniform;
  spectral::NonUniformOptions nonuniform;
};

// [spectral_uniform] / [spectral_nonuniform] from `ini_path` (both optional
// sections; defaults when the path is empty).
SpectralOptions LoadSpectralOptions(const std::string& ini_path);

// Fits a model of `kind` ("uniform" or "nonuniform") of `order` to the
// timeline. Uniform models need binary samples on a regular grid.
spectral::Model FitModel(const std::string& kind, const spectral::Timeline& timeline,
                         const SpectralOptions& options, int order);

double Estimate(const spectral::Model& model, double t_s);
// The timeline's known samples (unknowns are gaps).
std::vector<spectral::TimedSample> KnownSamples(const spectral::Timeline& timeline);
// Thresholded error, MSE and mismatches of the model on `samples`.
spectral::SampleErrors Score(const spectral::Model& model,
                             std::span<const spectral::TimedSample> samples);
// Bytes of the model's encoded file.
size_t ModelBytes(const spectral::Model& model);
// The size of the lossless outlier set: the uniform model's stored interval
// boundaries; for the non-uniform model (which keeps no outlier set) the
// training samples whose thresholded estimate is wrong.
size_t OutlierCount(const spectral::Model& model, const spectral::Timeline& train);

// "0-5", "0..5", "3" or "0,2,4" -> orders (UsageError otherwise).
std::vector<int> ParseOrders(const std::string& text);

}  // namespace evermap::app
