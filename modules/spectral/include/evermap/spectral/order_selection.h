// Model order selection (FreMEn): fit one model per order 0..max on training
// samples, measure it on the training samples and on held-out samples, and
// choose the order by held-out error.
//
// Errors, over a set of samples (t, s) with s in [0, 1] and estimate e(t):
//   error       fraction of samples with StateOf(e(t)) != StateOf(s)
//               (one threshold convention: >= 0.5, component.h)
//   mse         mean of (e(t) − s)²
//   outliers    number of TRAINING samples with StateOf(e(t)) != StateOf(s):
//               the size the lossless outlier set of that model would have
// Choice: the smallest order whose held-out error is <= (minimal held-out
// error + tolerance); with tolerance 0 that is the smallest order with the
// minimal held-out error. Without held-out samples the training error is
// used instead.
//
// The fitting is a callback so that any model kind plugs in: fit(order)
// returns a predictor t ↦ clamped estimate. SelectNonUniformOrder() is the
// ready-made version for NonUniformModel.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "evermap/spectral/nonuniform_model.h"

namespace evermap::spectral {

struct OrderError {
  int order = 0;
  double train_error = 0.0;
  double train_mse = 0.0;
  double heldout_error = 0.0;  // 0 when there are no held-out samples
  double heldout_mse = 0.0;
  uint64_t outliers = 0;
};

struct OrderSelection {
  std::vector<OrderError> table;  // the orders tried, in order
  int chosen_order = 0;
};

using Predictor = std::function<double(double t_s)>;
using FitFunction = std::function<Predictor(int order)>;

// Tries `orders` (any non-empty list of orders >= 0; the table follows its
// order, and "the smallest order" of the choice means the first in the list).
// std::invalid_argument if `orders` is empty or holds a negative order,
// tolerance < 0 or `fit` returns an empty predictor.
OrderSelection SelectOrder(std::span<const TimedSample> train, std::span<const TimedSample> heldout,
                           std::span<const int> orders, const FitFunction& fit, double tolerance = 0.0);
// The orders 0..max_order (std::invalid_argument if max_order < 0).
OrderSelection SelectOrder(std::span<const TimedSample> train,
                           std::span<const TimedSample> heldout, int max_order,
                           const FitFunction& fit, double tolerance = 0.0);

// Fits NonUniformModel(options with each order, t0) once (the sums do not
// depend on the order) and evaluates every order.
OrderSelection SelectNonUniformOrder(std::span<const TimedSample> train,
                                     std::span<const TimedSample> heldout,
                                     const NonUniformOptions& options, int max_order,
                                     double tolerance = 0.0);

// Error fraction and mse of a predictor over samples (helpers, exposed for
// reports). error_count receives the number of mismatched states.
struct SampleErrors {
  uint64_t mismatches = 0;
  double error = 0.0;
  double mse = 0.0;
};
SampleErrors EvaluatePredictor(std::span<const TimedSample> samples, const Predictor& predict);

// Splits samples by time: those with t < split_t_s train, the rest held out.
struct SampleSplit {
  std::vector<TimedSample> train;
  std::vector<TimedSample> heldout;
};
SampleSplit SplitAtTime(std::span<const TimedSample> samples, double split_t_s);

}  // namespace evermap::spectral
