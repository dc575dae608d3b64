// `evermap spectral fit | predict | info`: FreMEn models of binary states.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>

#include "app_context.h"
#include "evermap/core/atomic_file.h"
#include "evermap/core/error.h"
#include "evermap/core/text.h"
#include "evermap/spectral/model_scoring.h"
#include "evermap/spectral/timeline.h"
#include "spectral_common.h"

namespace evermap::app {
namespace {

struct TimelineArgs {
  std::string input;
  std::optional<double> sample_period_s;
  double t0_s = 0.0;
};

void AddTimelineOptions(CLI::App& cmd, TimelineArgs& a, const std::string& flag,
                        const std::string& what, AppContext& ctx) {
  ctx.Reads(cmd.add_option(flag, a.input, what)->required()->type_name("FILE"));
  cmd.add_option("--sample-period", a.sample_period_s,
                 "Seconds between samples when the file has one state per line (0, 1, p or ?)")
      ->type_name("S");
  cmd.add_option("--t0", a.t0_s, "Time of the first sample in seconds (one-per-line form)")
      ->type_name("T");
}

spectral::Timeline ReadTimelineArgs(const TimelineArgs& a) {
  return spectral::ReadTimeline(a.input, {a.sample_period_s, a.t0_s});
}

// ---- fit -------------------------------------------------------------------
struct FitArgs {
  TimelineArgs timeline;
  std::string kind = "uniform";
  int order = 2;
  std::string ini;
  std::string output;
  bool json = false;
};

void RunFit(const FitArgs& a, AppContext& ctx) {
  const SpectralOptions options = LoadSpectralOptions(a.ini);
  const spectral::Timeline timeline = ReadTimelineArgs(a.timeline);
  const auto start = std::chrono::steady_clock::now();
  const spectral::Model model = FitModel(a.kind, timeline, options, a.order);
  const double fit_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  spectral::SaveModel(a.output, model);
  nlohmann::json j = {{"model", a.output},
                      {"kind", spectral::KindName(model)},
                      {"samples", timeline.size()},
                      {"order", a.order},
                      {"outliers", spectral::OutlierCount(model, timeline)},
                      {"bytes", spectral::EncodeModel(model).size()},
                      {"fit_ms", fit_ms}};
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "wrote " << a.output << ": " << j["kind"].get<std::string>() << " model of order "
              << a.order << " from " << timeline.size() << " samples, " << j["outliers"]
              << " outliers, " << j["bytes"] << " bytes, fitted in " << FormatFixed(fit_ms, 2)
              << " ms\n";
  }
  ctx.logger.Info("model saved to " + a.output);
}

// ---- predict ---------------------------------------------------------------
struct PredictArgs {
  std::string model;
  std::string times;
  std::optional<double> from, to, step;
  std::string output;
};

std::vector<double> QueryTimes(const PredictArgs& a) {
  std::vector<double> times;
  if (!a.times.empty()) {
    if (a.from || a.to || a.step) throw UsageError("give either --times or --from/--to/--step");
    times = spectral::ReadQueryTimes(a.times);
    return times;
  }
  if (!a.from || !a.to || !a.step) throw UsageError("give --times FILE or all of --from, --to, --step");
  const double max_abs = spectral::TimelineLimits{}.max_abs_time_s;
  for (const auto& [name, value] : {std::pair<const char*, double>{"--from", *a.from}, {"--to", *a.to}}) {
    if (!(std::abs(value) <= max_abs)) {
      char shown[32];
      std::snprintf(shown, sizeof shown, "%g", value);
      throw UsageError(std::string(name) + " " + shown + ": expected a finite time within ±1e11 s");
    }
  }
  if (!(*a.step > 0) || !std::isfinite(*a.step)) throw UsageError("--step: expected a finite number of seconds > 0");
  if (*a.to < *a.from) throw UsageError("need --to >= --from");
  const double n = std::floor((*a.to - *a.from) / *a.step);
  if (n > 1e8) throw UsageError("--from/--to/--step would give more than 10^8 times");
  for (int64_t i = 0; i <= static_cast<int64_t>(n); ++i) times.push_back(*a.from + i * *a.step);
  return times;
}

void RunPredict(const PredictArgs& a) {
  const spectral::Model model = spectral::LoadModel(a.model);
  std::string out;
  char line[96];
  for (double t : QueryTimes(a)) {
    std::snprintf(line, sizeof(line), "%.17g %.6f\n", t, spectral::Estimate(model, t));
    out += line;
  }
  if (a.output.empty()) {
    std::cout << out;
  } else {
    WriteFileAtomically(a.output, out);
  }
}

// ---- info ------------------------------------------------------------------
nlohmann::json ModelJson(const std::string& path, const spectral::Model& model) {
  nlohmann::json j;
  j["model"] = path;
  j["kind"] = spectral::KindName(model);
  j["bytes"] = spectral::EncodeModel(model).size();
  std::span<const spectral::Component> components;
  if (const auto* u = std::get_if<spectral::UniformModel>(&model)) {
    j["t0_s"] = u->t0_s();
    j["sample_period_s"] = u->dt_s();
    j["samples"] = u->sample_count();
    j["known_samples"] = u->known_count();
    j["outliers"] = u->outliers().size();
    j["gap_boundaries"] = u->gaps().size();
    j["gain"] = u->gain();
    components = u->components();
  } else {
    const auto& n = std::get<spectral::NonUniformModel>(model);
    j["t0_s"] = n.t0_s().value_or(0.0);
    j["samples"] = n.sample_count();
    j["span_s"] = n.span_s();
    j["candidates"] = n.candidates().size();
    j["gain"] = n.gain();
    components = n.components();
  }
  j["order"] = components.size();
  j["components"] = nlohmann::json::array();
  for (const auto& c : components) {
    j["components"].push_back({{"period_h", c.period_s / 3600.0},
                               {"amplitude", c.amplitude},
                               {"phase_deg", c.phase_rad * 180.0 / std::numbers::pi}});
  }
  return j;
}

void RunInfo(const std::string& path, bool json) {
  const nlohmann::json j = ModelJson(path, spectral::LoadModel(path));
  if (json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "model:      " << path << " (" << j["kind"].get<std::string>() << ", "
            << j["bytes"] << " bytes)\n";
  std::cout << "samples:    " << j["samples"] << "\n";
  std::cout << "gain:       " << FormatFixed(j["gain"].get<double>(), 6) << "\n";
  if (j.contains("outliers")) std::cout << "outliers:   " << j["outliers"] << "\n";
  std::cout << "components: " << j["order"] << "\n";
  char line[128];
  std::snprintf(line, sizeof(line), "  %14s %12s %12s\n", "period_h", "amplitude", "phase_deg");
  std::cout << line;
  for (const auto& c : j["components"]) {
    std::snprintf(line, sizeof(line), "  %14.4f %12.6f %12.2f\n", c["period_h"].get<double>(),
                  c["amplitude"].get<double>(), c["phase_deg"].get<double>());
    std::cout << line;
  }
}

}  // namespace

void AddSpectralEvalCommand(CLI::App& group, AppContext& ctx);

void AddSpectralCommands(CLI::App& root, AppContext& ctx) {
  auto* group = root.add_subcommand(
      "spectral", "FreMEn spectral models of binary states: fit, predict, evaluate, inspect");
  group->require_subcommand(1);

  auto fit_args = std::make_shared<FitArgs>();
  auto* fit = group->add_subcommand("fit", "Fit a model to a timeline and save it (*.fre)");
  AddTimelineOptions(*fit, fit_args->timeline, "--input", "Timeline: \"t s\" lines, or one state per line with --sample-period", ctx);
  fit->add_option("--kind", fit_args->kind, "uniform (FFT, lossless) or nonuniform")
      ->check(CLI::IsMember({"uniform", "nonuniform"}))
      ->capture_default_str();
  fit->add_option("--order", fit_args->order, "Number of periodic components")
      ->check(CLI::Range(0, 4096))
      ->capture_default_str();
  ctx.Reads(AddIniOption(*fit, fit_args->ini, "[spectral_uniform] / [spectral_nonuniform], e.g. ini/spectral.ini"));
  ctx.Writes(AddOutputOption(*fit, fit_args->output, "Model file to write", /*required=*/true));
  AddJsonFlag(*fit, fit_args->json);
  fit->callback([fit_args, &ctx] { RunFit(*fit_args, ctx); });

  auto predict_args = std::make_shared<PredictArgs>();
  auto* predict = group->add_subcommand("predict", "Print \"t p\" lines: the model's probability at each time");
  ctx.Reads(predict->add_option("--model", predict_args->model, "Model file")->required()->type_name("FILE"));
  ctx.Reads(predict->add_option("--times", predict_args->times, "File with one time (s) per line")->type_name("FILE"));
  predict->add_option("--from", predict_args->from, "First time (s)")->type_name("T");
  predict->add_option("--to", predict_args->to, "Last time (s)")->type_name("T");
  predict->add_option("--step", predict_args->step, "Step (s)")->type_name("S");
  ctx.Writes(AddOutputOption(*predict, predict_args->output, "Write the lines to this file", false));
  predict->callback([predict_args] { RunPredict(*predict_args); });

  auto info_model = std::make_shared<std::string>();
  auto info_json = std::make_shared<bool>(false);
  auto* info = group->add_subcommand("info", "Show a model's components, gain, outliers and size");
  info->add_option("--model", *info_model, "Model file")->required()->type_name("FILE");
  AddJsonFlag(*info, *info_json);
  info->callback([info_model, info_json] { RunInfo(*info_model, *info_json); });

  AddSpectralEvalCommand(*group, ctx);
}

}  // namespace evermap::app
