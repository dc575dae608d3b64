// `evermap spectral eval`: fit every requested order on a training timeline
// and measure each on held-out timelines (thresholded error, MSE).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app_context.h"
#include "evermap/core/error.h"
#include "evermap/eval/order_evaluation.h"
#include "orders_arg.h"
#include "spectral_common.h"

namespace evermap::app {
namespace {

// Far beyond any useful model; bounds the work a typo can ask for.
constexpr int kMaxOrder = 4096;

struct EvalArgs {
  std::string train;
  std::vector<std::string> tests;
  std::optional<double> sample_period_s;
  double t0_s = 0.0;
  std::string kind = "uniform";
  std::string orders = "0-5";
  std::string ini;
  bool json = false;
};

// In the one-per-line form each file continues the timeline of the one
// before it (the door week, then day 8, then day 9).
std::vector<spectral::Timeline> ReadAll(const EvalArgs& a) {
  std::vector<spectral::Timeline> all;
  double t0 = a.t0_s;
  std::vector<std::string> paths{a.train};
  paths.insert(paths.end(), a.tests.begin(), a.tests.end());
  for (const std::string& p : paths) {
    all.push_back(spectral::ReadTimeline(p, {a.sample_period_s, t0}));
    if (a.sample_period_s) t0 += *a.sample_period_s * static_cast<double>(all.back().size());
  }
  return all;
}

void RunEval(const EvalArgs& a, AppContext& ctx) {
  const std::vector<int> orders = ParseOrders("--orders", a.orders, kMaxOrder);
  const SpectralOptions options = LoadSpectralOptions(a.ini);
  const std::vector<spectral::Timeline> timelines = ReadAll(a);
  const spectral::Timeline& train = timelines[0];
  const eval::OrderEvaluation result = eval::EvaluateOrders(
      train, std::span(timelines).subspan(1), orders,
      [&](int order) { return FitModel(a.kind, train, options, order); },
      [&](int order) { ctx.logger.Info("order " + std::to_string(order) + " done"); });

  nlohmann::json rows = nlohmann::json::array();
  for (const eval::OrderScore& r : result.rows) {
    nlohmann::json row = {{"order", r.order},
                          {"fit_ms", r.fit_ms},
                          {"bytes", r.bytes},
                          {"outliers", r.outliers},
                          {"train_error", r.train.error},
                          {"train_mse", r.train.mse},
                          {"tests", nlohmann::json::array()}};
    for (size_t k = 0; k < r.tests.size(); ++k) {
      row["tests"].push_back({{"file", a.tests[k]}, {"error", r.tests[k].error}, {"mse", r.tests[k].mse}});
    }
    rows.push_back(row);
  }
  const int best = result.best_order;
  const double best_error = result.best().tests.front().error;
  if (a.json) {
    const nlohmann::json j = {{"train", a.train},     {"kind", a.kind},
                              {"samples", train.size()}, {"orders", rows},
                              {"best_order", best}};
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("train: %s (%zu samples), kind %s\n", a.train.c_str(), train.size(), a.kind.c_str());
  std::printf("%5s %9s %8s %9s %10s", "order", "fit_ms", "bytes", "outliers", "train_err");
  for (const auto& t : a.tests) {
    const std::string name = std::filesystem::path(t).filename().string();
    std::printf(" %14s %9s", (name + " err").c_str(), "mse");
  }
  std::printf("\n");
  for (const auto& r : rows) {
    std::printf("%5d %9.2f %8zu %9zu %9.2f%%", r["order"].get<int>(), r["fit_ms"].get<double>(),
                r["bytes"].get<size_t>(), r["outliers"].get<size_t>(),
                100.0 * r["train_error"].get<double>());
    for (const auto& t : r["tests"]) {
      std::printf(" %13.2f%% %9.4f", 100.0 * t["error"].get<double>(), t["mse"].get<double>());
    }
    std::printf("\n");
  }
  std::printf("best order on %s: %d (error %.2f%%)\n", a.tests.front().c_str(), best,
              100.0 * best_error);
}

}  // namespace

void AddSpectralEvalCommand(CLI::App& group, AppContext& ctx) {
  auto args = std::make_shared<EvalArgs>();
  auto* eval = group.add_subcommand(
      "eval", "Fit each order on a training timeline and score it on held-out timelines");
  eval->add_option("--train", args->train, "Training timeline")->required()->type_name("FILE");
  eval->add_option("--test", args->tests, "Held-out timeline (repeatable)")
      ->required()
      ->type_name("FILE");
  eval->add_option("--sample-period", args->sample_period_s,
                   "Seconds between samples for one-state-per-line files; each file then "
                   "continues the timeline of the one before it")
      ->type_name("S");
  eval->add_option("--t0", args->t0_s, "Time of the first training sample (s)")->type_name("T");
  eval->add_option("--kind", args->kind, "uniform or nonuniform")
      ->check(CLI::IsMember({"uniform", "nonuniform"}))
      ->capture_default_str();
  eval->add_option("--orders", args->orders, "Orders to try: 0-5, 0..5, 2 or 0,2,4")
      ->capture_default_str();
  AddIniOption(*eval, args->ini, "[spectral_uniform] / [spectral_nonuniform]");
  AddJsonFlag(*eval, args->json);
  eval->callback([args, &ctx] { RunEval(*args, ctx); });
}

}  // namespace evermap::app
