// Spectral model orders scored on held-out data (`evermap spectral eval`,
// and the order columns of the experiment reports): every requested order is
// fitted once on the training timeline and measured on it and on each
// held-out timeline (thresholded error, MSE). The best order is chosen by
// spectral::SelectOrder's rule on the first held-out timeline: the first
// order in the list with the smallest error.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "evermap/spectral/model_file.h"
#include "evermap/spectral/order_selection.h"
#include "evermap/spectral/timeline.h"

namespace evermap::eval {

struct OrderScore {
  int order = 0;
  double fit_ms = 0.0;     // wall time of the fit
  uint64_t bytes = 0;      // encoded model file
  uint64_t outliers = 0;   // spectral::OutlierCount on the training timeline
  spectral::SampleErrors train;
  std::vector<spectral::SampleErrors> tests;  // one per held-out timeline
};

struct OrderEvaluation {
  std::vector<OrderScore> rows;  // in the requested order
  int best_order = 0;
  // The row of best_order (its tests.front().error is the error it was chosen by).
  const OrderScore& best() const;
};

using ModelFit = std::function<spectral::Model(int order)>;

// `tests` must not be empty, `orders` neither (std::invalid_argument).
// `on_order` (may be empty) is called after each order.
OrderEvaluation EvaluateOrders(const spectral::Timeline& train, std::span<const spectral::Timeline> tests,
                               std::span<const int> orders, const ModelFit& fit,
                               const std::function<void(int order)>& on_order = {});

}  // namespace evermap::eval
