// `evermap experiment table1 --world office -o out/table1/`: a week of
// patrols, a test day right after it and one three months later, both
// modalities at orders 0..4, with the report. Wiring only.
#include "experiment_table1_command.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "evermap/core/error.h"
#include "evermap/core/progress.h"
#include "evermap/core/text.h"
#include "evermap/core/time.h"
#include "evermap/eval/table1_experiment.h"
#include "evermap/eval/table1_report.h"
#include "orders_arg.h"
#include "pipeline_configs.h"
#include "sim_common.h"

namespace evermap::app {
namespace {

struct Table1Args {
  std::string world = "office";
  std::string start = "2026-11-02";
  int days = 7;
  int period_min = 10;
  int far_days = 91;
  std::string orders = "0..4";
  uint64_t seed = 1;
  int threads = 2;
  std::string ini, temporal_ini, sim_ini, output, command;
};

void RunTable1(const Table1Args& a, AppContext& ctx) {
  namespace fs = std::filesystem;
  eval::Table1Options options;
  options.start = ParseIsoUtc(a.start.size() == 10 ? a.start + "T00:00" : a.start);
  options.train_days = a.days;
  options.patrol_period_min = a.period_min;
  options.far_offset_days = a.far_days;
  options.seed = a.seed;
  options.threads = a.threads;
  if (auto e = options.Validate()) throw UsageError("experiment table1: " + *e);
  // The arguments first, then the files.
  const PlacesConfig places = LoadPlacesConfig(a.ini);
  const TemporalConfig temporal = LoadTemporalConfig(a.temporal_ini);
  const int max_order = std::min(places.places.model.max_order, temporal.octree.max_order);
  options.orders = ParseOrders("--order", a.orders, max_order, "both modalities' max_order");
  eval::Table1Config config{places.places, places.frames, temporal.octree, temporal.registration,
                            temporal.localisation};
  const SimConfig sim_config = LoadSimConfig(a.sim_ini);
  const sim::World world = LoadWorldArg(a.world);
  if (fs::exists(a.output) && !fs::is_directory(a.output)) {
    throw UsageError("-o " + a.output + ": exists and is not a folder");
  }
  fs::create_directories(a.output);

  ProgressLine progress("table1", 1000, ctx.ShowProgress(), "");
  const eval::Table1Result result = eval::RunTable1Experiment(
      world, sim_config.rig, sim_config.record, options, config, [&](const std::string& step, double fraction) {
        progress.set_label("table1 (" + step + ")");
        progress.Update(static_cast<uint64_t>(fraction * 1000));
      });
  progress.Finish();
  eval::Table1ReportContext context{a.command, world.name()};
  eval::WriteTable1Report(result, context, a.output);

  std::cout << "table1 experiment: " << result.training_frames << " training observations over " << a.days
            << " days, test days " << FormatIsoUtc(result.test_days[0]).substr(0, 10) << " and "
            << FormatIsoUtc(result.test_days[1]).substr(0, 10) << " (" << FormatFixed(result.total_wall_s, 1)
            << " s)\n";
  std::cout << "  error % by order (measured / paper):\n";
  for (size_t m = 0; m < 2; ++m) {
    for (size_t h = 0; h < 2; ++h) {
      std::string line = std::string("    ") + eval::kModalityNames[m] + (h == 0 ? ", next day:" : ", far day: ");
      for (const eval::OrderErrors& e : result.results[m][h].per_order) {
        const double paper = eval::PaperErrorPct(eval::Modality(m), h, e.order);
        line += "  " + std::to_string(e.order) + ": " + FormatFixed(100.0 * e.rate(), 1) +
                (paper >= 0 ? "/" + FormatFixed(paper, 0) : "");
      }
      std::cout << line << "\n";
    }
  }
  std::cout << "report: " << (fs::path(a.output) / "report.md").string() << "\n";
}

}  // namespace

void AddTable1Command(CLI::App& experiment, AppContext& ctx) {
  auto args = std::make_shared<Table1Args>();
  auto* cmd = experiment.add_subcommand(
      "table1", "Krajnik et al.'s Table I: place recognition by image features and occupancy, static vs spectral");
  cmd->add_option("--world", args->world, "World file, or a name N for ini/worlds/N.ini")
      ->capture_default_str()
      ->type_name("W");
  cmd->add_option("--start", args->start, "First training day (UTC date)")->capture_default_str();
  cmd->add_option("--days", args->days, "Training days")->capture_default_str();
  cmd->add_option("--period", args->period_min, "Patrol period in minutes")->capture_default_str();
  cmd->add_option("--far-days", args->far_days, "Days from the first test day to the second")->capture_default_str();
  cmd->add_option("--order", args->orders, "Orders to compare: 0..4, 2 or 0,2,4")->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of the training patrol (test days: seed + 1, seed + 2)")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "Rendering threads")->capture_default_str();
  ctx.Reads(AddIniOption(*cmd, args->ini, "[places_*] sections, e.g. ini/places_features.ini"));
  ctx.Reads(cmd->add_option("--temporal-ini", args->temporal_ini, "[temporal_*] sections, e.g. ini/temporal.ini")
                ->type_name("FILE"));
  ctx.Reads(cmd->add_option("--sim-ini", args->sim_ini, "e.g. ini/sim.ini")->type_name("FILE"));
  ctx.Writes(AddOutputOption(*cmd, args->output, "Output folder (report.md, table1.csv, summary.json, PNGs)", true));
  ctx.Reads(cmd->get_option("--world"));
  cmd->callback([args, &ctx, cmd] {
    args->command = "evermap experiment table1";
    for (const CLI::Option* o : cmd->get_options()) {
      if (o->count() == 0 || o->get_name() == "--help") continue;
      args->command += " " + o->get_name();
      if (o->get_expected_min() > 0) args->command += " " + o->as<std::string>();
    }
    RunTable1(*args, ctx);
  });
}

}  // namespace evermap::app
