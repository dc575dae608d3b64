// A model of either kind (model_file.h: Model) measured against samples:
// what order selection, `spectral fit`/`eval` and the experiment reports
// all need, in one place.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "evermap/spectral/model_file.h"
#include "evermap/spectral/order_selection.h"
#include "evermap/spectral/timeline.h"

namespace evermap::spectral {

// The model's clamped estimate p(t).
double Estimate(const Model& model, double t_s);

// The timeline's known samples (unknown samples are gaps, never zeros).
std::vector<TimedSample> KnownSamples(const Timeline& timeline);

// Thresholded error, MSE and mismatches of the model on `samples`.
SampleErrors Score(const Model& model, std::span<const TimedSample> samples);

// The size of the lossless outlier set: the uniform model's stored interval
// boundaries; for the non-uniform model (which keeps no outlier set) the
// training samples whose thresholded estimate is wrong.
uint64_t OutlierCount(const Model& model, const Timeline& train);

}  // namespace evermap::spectral
