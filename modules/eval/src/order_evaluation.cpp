#include "evermap/eval/order_evaluation.h"

#include <chrono>
#include <memory>
#include <stdexcept>

#include "evermap/spectral/model_scoring.h"

namespace evermap::eval {

OrderEvaluation EvaluateOrders(const spectral::Timeline& train, std::span<const spectral::Timeline> tests,
                               std::span<const int> orders, const ModelFit& fit,
                               const std::function<void(int order)>& on_order) {
  if (tests.empty()) throw std::invalid_argument("EvaluateOrders: no held-out timeline");
  const std::vector<spectral::TimedSample> train_samples = spectral::KnownSamples(train);
  std::vector<std::vector<spectral::TimedSample>> test_samples;
  for (const spectral::Timeline& t : tests) test_samples.push_back(spectral::KnownSamples(t));

  OrderEvaluation out;
  const spectral::OrderSelection selection = spectral::SelectOrder(
      train_samples, test_samples.front(), orders, [&](int order) -> spectral::Predictor {
        const auto start = std::chrono::steady_clock::now();
        auto model = std::make_shared<spectral::Model>(fit(order));
        OrderScore row;
        row.order = order;
        row.fit_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        row.bytes = spectral::EncodeModel(*model).size();
        row.outliers = spectral::OutlierCount(*model, train);
        row.train = spectral::Score(*model, train_samples);
        for (const auto& samples : test_samples) row.tests.push_back(spectral::Score(*model, samples));
        out.rows.push_back(std::move(row));
        if (on_order) on_order(order);
        return [model](double t) { return spectral::Estimate(*model, t); };
      });
  out.best_order = selection.chosen_order;
  return out;
}

const OrderScore& OrderEvaluation::best() const {
  for (const OrderScore& r : rows) {
    if (r.order == best_order) return r;
  }
  throw std::logic_error("OrderEvaluation: no row for the best order");
}

}  // namespace evermap::eval
