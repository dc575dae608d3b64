// `evermap experiment episodic`: the eight-week episodic navigation
// experiment in the simulated office with its report
// (eval/episodic_experiment.h, eval/episodic_report.h). Wiring only.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "app_context.h"
#include "evermap/core/error.h"
#include "evermap/core/progress.h"
#include "evermap/core/text.h"
#include "evermap/core/time.h"
#include "evermap/eval/episodic_experiment.h"
#include "evermap/eval/episodic_report.h"
#include "evermap/eval/episodic_summary.h"
#include "evermap/navigation/navigation_config.h"
#include "experiment_table1_command.h"
#include "map_input.h"
#include "sim_common.h"

namespace evermap::app {
namespace {

struct EpisodicArgs {
  std::string world = "office";
  std::string start = "2026-11-02";
  int weeks = 8;
  int runs = 38;
  std::string route;
  std::string output;
  std::string ini;
  std::string navigation_ini;
  std::string sim_ini;
  uint64_t seed = 1;
  int threads = 2;
  bool keep_rawlogs = false;
  std::string command;
};

Ticks ParseStartDay(const std::string& text) {
  const std::string iso = text.size() == 10 ? text + "T00:00" : text;
  return ParseIsoUtc(iso);
}

void RunEpisodic(const EpisodicArgs& a, AppContext& ctx) {
  namespace fs = std::filesystem;
  eval::EpisodicOptions options;
  options.schedule.start = ParseStartDay(a.start);
  options.schedule.weeks = a.weeks;
  options.schedule.runs = a.runs;
  options.schedule.seed = a.seed;
  options.route = a.route;
  options.threads = a.threads;
  if (auto e = options.Validate()) throw UsageError("experiment episodic: " + *e);
  // The arguments first, then the files.
  const MapConfig map_config = LoadMapConfig(a.ini);
  const navigation::NavigationConfig nav_config = navigation::NavigationConfig::Load(a.navigation_ini);
  const SimConfig sim_config = LoadSimConfig(a.sim_ini);
  const sim::World world = LoadWorldArg(a.world);
  if (fs::exists(a.output) && !fs::is_directory(a.output)) {
    throw UsageError("-o " + a.output + ": exists and is not a folder");
  }
  fs::create_directories(a.output);
  if (a.keep_rawlogs) {
    options.rawlog_dir = (fs::path(a.output) / "rawlogs").string();
    fs::create_directories(options.rawlog_dir);
  }

  // "episodic (static 12/38, adaptive 11/38): 30% (23/76) 61.0 s, ~142 s left"
  ProgressLine progress("episodic", 2 * static_cast<uint64_t>(a.runs), ctx.ShowProgress(), " runs");
  int robot_done[2] = {0, 0};
  auto on_run = [&](size_t done, size_t, eval::Robot robot) {
    ++robot_done[robot == eval::Robot::kAdaptive ? 1 : 0];
    progress.set_label("episodic (static " + std::to_string(robot_done[0]) + "/" + std::to_string(a.runs) +
                       ", adaptive " + std::to_string(robot_done[1]) + "/" + std::to_string(a.runs) + ")");
    progress.Update(done);
  };
  const eval::EpisodicResult result = eval::RunEpisodicExperiment(
      world, sim_config.rig, sim_config.record, map_config.pipeline, map_config.features, nav_config, options, on_run);
  progress.Finish();
  // Counted: the runs after the first week; a one-week experiment counts all.
  const Ticks week_one_end =
      options.schedule.start + (a.weeks > 1 ? 7 * 86400 * kTicksPerSecond : Ticks{0});
  const eval::EpisodicSummary summary = eval::Summarise(result, week_one_end);
  eval::ReportContext context;
  context.command = a.command;
  context.world_name = world.name();
  context.views_per_node = map_config.pipeline.update.views_per_node;
  eval::WriteEpisodicReport(result, summary, world, context, a.output);

  const eval::RobotSummary& st = summary.static_robot;
  const eval::RobotSummary& ad = summary.adaptive_robot;
  std::cout << "episodic experiment: " << a.runs << " runs per robot over " << a.weeks << " weeks from "
            << FormatIsoUtc(options.schedule.start) << " (" << FormatFixed(result.wall_s, 1) << " s)\n";
  std::cout << "  best-view similarity after week 1: static " << FormatFixed(st.best_view_similarity_mean, 1) << " ± "
            << FormatFixed(st.best_view_similarity_std, 1) << ", adaptive "
            << FormatFixed(ad.best_view_similarity_mean, 1) << " ± " << FormatFixed(ad.best_view_similarity_std, 1)
            << " (ratio " << FormatFixed(summary.best_view_ratio, 2) << "; paper 170.9 ± 84.6 vs 255.7 ± 92.6)\n";
  std::cout << "  along the path: static " << FormatFixed(st.path_similarity_mean, 1) << ", adaptive "
            << FormatFixed(ad.path_similarity_mean, 1) << " (ratio " << FormatFixed(summary.path_ratio, 2) << ")\n";
  std::cout << "  length: static " << FormatFixed(st.length_mean_m, 2) << " ± " << FormatFixed(st.length_std_m, 2)
            << " m, adaptive " << FormatFixed(ad.length_mean_m, 2) << " ± " << FormatFixed(ad.length_std_m, 2)
            << " m (paper 19.9 ± 0.8 m)\n";
  std::cout << "  reached the last node: static " << st.runs_reached_goal << "/" << st.runs << ", adaptive "
            << ad.runs_reached_goal << "/" << ad.runs << "; collisions " << st.collisions << " / " << ad.collisions
            << "; failed runs (all) " << st.failed << " / " << ad.failed << "\n";
  std::cout << "report: " << (fs::path(a.output) / "report.md").string() << "\n";
}

}  // namespace

void AddExperimentCommands(CLI::App& root, AppContext& ctx) {
  auto* experiment = root.add_subcommand("experiment", "The papers' experiments, end to end, with a report");
  experiment->require_subcommand(1);
  AddTable1Command(*experiment, ctx);
  auto args = std::make_shared<EpisodicArgs>();
  auto* cmd = experiment->add_subcommand(
      "episodic", "Dayoub et al.'s episodic navigation experiment: static vs adaptive map, weeks of runs");
  cmd->add_option("--world", args->world, "World file, or a name N for ini/worlds/N.ini")
      ->capture_default_str()
      ->type_name("W");
  cmd->add_option("--start", args->start, "Day 1, a Monday (UTC date, e.g. 2026-11-02)")->capture_default_str();
  cmd->add_option("--weeks", args->weeks, "Weeks of runs")->capture_default_str();
  cmd->add_option("--runs", args->runs, "Runs per robot, at most one per weekday")->capture_default_str();
  cmd->add_option("--route", args->route, "Route (default: every node in order)")->type_name("R");
  cmd->add_option("--seed", args->seed, "Seed of the schedule's times and the runs' start offsets and noise")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "1, or 2: the two robots side by side")->capture_default_str();
  cmd->add_flag("--keep-rawlogs", args->keep_rawlogs, "Also write every run as a rawlog (in <out>/rawlogs/)");
  AddIniOption(*cmd, args->ini, "map pipeline and vision sections, e.g. ini/map.ini");
  cmd->add_option("--navigation-ini", args->navigation_ini, "e.g. ini/navigation.ini")->type_name("FILE");
  cmd->add_option("--sim-ini", args->sim_ini, "e.g. ini/sim.ini")->type_name("FILE");
  ctx.Writes(AddOutputOption(*cmd, args->output, "Output folder (report.md, runs.csv, summary.json, PNGs)", true));
  for (const char* input : {"--world", "--ini", "--navigation-ini", "--sim-ini"}) ctx.Reads(cmd->get_option(input));
  cmd->callback([args, &ctx, cmd] {
    args->command = "evermap experiment episodic";
    for (const CLI::Option* o : cmd->get_options()) {
      if (o->count() == 0 || o->get_name() == "--help") continue;
      args->command += " " + o->get_name();
      if (o->get_expected_min() > 0) args->command += " " + o->as<std::string>();
    }
    RunEpisodic(*args, ctx);
  });
}

}  // namespace evermap::app
