// Shared wiring of the `evermap spectral ...` commands: reading timelines,
// options and fitting the chosen model kind.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "evermap/spectral/model_file.h"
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

}  // namespace evermap::app
