#include "evermap/spectral/order_selection.h"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>

namespace evermap::spectral {

SampleErrors EvaluatePredictor(std::span<const TimedSample> samples, const Predictor& predict) {
  SampleErrors out;
  if (samples.empty()) return out;
  double squared = 0.0;
  for (const TimedSample& s : samples) {
    const double e = predict(s.t_s);
    if (StateOf(e) != StateOf(s.value)) ++out.mismatches;
    squared += (e - s.value) * (e - s.value);
  }
  const double n = static_cast<double>(samples.size());
  out.error = static_cast<double>(out.mismatches) / n;
  out.mse = squared / n;
  return out;
}

OrderSelection SelectOrder(std::span<const TimedSample> train, std::span<const TimedSample> heldout,
                           std::span<const int> orders, const FitFunction& fit, double tolerance) {
  if (orders.empty()) throw std::invalid_argument("SelectOrder: no orders");
  if (!(tolerance >= 0.0)) throw std::invalid_argument("SelectOrder: tolerance < 0");
  OrderSelection out;
  for (const int order : orders) {
    if (order < 0) throw std::invalid_argument("SelectOrder: order " + std::to_string(order) + " < 0");
    const Predictor predict = fit(order);
    if (!predict) {
      throw std::invalid_argument("SelectOrder: fit(" + std::to_string(order) +
                                  ") returned no predictor");
    }
    const SampleErrors tr = EvaluatePredictor(train, predict);
    const SampleErrors ho = EvaluatePredictor(heldout, predict);
    out.table.push_back({order, tr.error, tr.mse, ho.error, ho.mse, tr.mismatches});
  }
  const bool use_heldout = !heldout.empty();
  const auto key = [&](const OrderError& e) { return use_heldout ? e.heldout_error : e.train_error; };
  double best = key(out.table[0]);
  for (const OrderError& e : out.table) best = std::min(best, key(e));
  for (const OrderError& e : out.table) {
    if (key(e) <= best + tolerance) {
      out.chosen_order = e.order;
      break;
    }
  }
  return out;
}

OrderSelection SelectOrder(std::span<const TimedSample> train, std::span<const TimedSample> heldout,
                           int max_order, const FitFunction& fit, double tolerance) {
  if (max_order < 0) throw std::invalid_argument("SelectOrder: max_order < 0");
  std::vector<int> orders(static_cast<size_t>(max_order) + 1);
  for (int o = 0; o <= max_order; ++o) orders[static_cast<size_t>(o)] = o;
  return SelectOrder(train, heldout, orders, fit, tolerance);
}

OrderSelection SelectNonUniformOrder(std::span<const TimedSample> train,
                                     std::span<const TimedSample> heldout,
                                     const NonUniformOptions& options, int max_order,
                                     double tolerance) {
  NonUniformOptions o = options;
  o.order = 0;
  auto model = std::make_shared<NonUniformModel>(o);
  model->Add(train);
  return SelectOrder(
      train, heldout, max_order,
      [&](int order) -> Predictor {
        auto fitted = std::make_shared<NonUniformModel>(*model);
        fitted->SetOrder(order);
        return [fitted](double t) { return fitted->Estimate(t); };
      },
      tolerance);
}

SampleSplit SplitAtTime(std::span<const TimedSample> samples, double split_t_s) {
  SampleSplit out;
  for (const TimedSample& s : samples) (s.t_s < split_t_s ? out.train : out.heldout).push_back(s);
  return out;
}

}  // namespace evermap::spectral
