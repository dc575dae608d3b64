// `evermap experiment table1 --world office -o out/table1/`: a week of
// patrols, a test day right after it and one three months later, both
// modalities at orders 0..4, with the report. Wiring only.
#include "experiment_table1_command.h"

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "evermap/core/atomic_file.h"
#include "evermap/core/error.h"
#include "evermap/core/progress.h"
#include "evermap/core/sha256.h"
#include "evermap/core/text.h"
#include "evermap/core/time.h"
#include "evermap/eval/table1_checkpoint.h"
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
  bool resume = false;
  bool keep_rawlogs = false;
  std::string stop_after;  // test hook, see --stop-after
  std::string ini, temporal_ini, sim_ini, output, command;
};

// What the options do not say about the inputs: the SHA-256 of every input
// file (a resumed run must read the same ones).
std::string InputsFingerprint(const Table1Args& a) {
  namespace fs = std::filesystem;
  const std::string world =
      fs::exists(a.world) || a.world.find('/') != std::string::npos ? a.world : "ini/worlds/" + a.world + ".ini";
  std::string text;
  for (const auto& [name, path] : {std::pair<const char*, std::string>{"world", world},
                                   {"ini", a.ini},
                                   {"temporal_ini", a.temporal_ini},
                                   {"sim_ini", a.sim_ini}}) {
    text += std::string(text.empty() ? "" : " ") + name + "=";
    text += path.empty() ? "-" : Sha256Hex(ReadFileBytes(path, uint64_t{1} << 28, "an input file"));
  }
  return text;
}

std::string Joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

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
  eval::Table1Checkpoint checkpoint = eval::Table1Checkpoint::Open(a.output, a.resume, options, InputsFingerprint(a));
  if (checkpoint.resumed()) {
    ctx.logger.Info("resuming " + (fs::path(a.output) / "progress.json").string() + ": completed " +
                    Joined(checkpoint.completed()));
  }
  eval::Table1Outputs outputs;
  outputs.checkpoint = &checkpoint;
  if (a.keep_rawlogs) outputs.rawlog_dir = (fs::path(a.output) / "rawlogs").string();
  if (!a.stop_after.empty()) {
    // Test hook: an interruption right after a stage was saved, through the
    // real SIGTERM path (signal_cleanup.h: exit 143).
    outputs.after_stage = [stop = a.stop_after](size_t stage) {
      if (eval::kTable1StageNames[stage] == stop) std::raise(SIGTERM);
    };
  }

  ProgressLine progress("table1", 1000, ctx.ShowProgress(), "");
  eval::Table1Result result;
  try {
    result = eval::RunTable1Experiment(
        world, sim_config.rig, sim_config.record, options, config,
        [&](const std::string& step, double fraction) {
          progress.set_label("table1 (" + step + ")");
          progress.Update(static_cast<uint64_t>(fraction * 1000));
        },
        outputs);
  } catch (const std::exception&) {
    progress.Finish();
    const std::vector<std::string> done = checkpoint.completed();
    ctx.logger.Error("table1: the run stopped; completed stages: " + (done.empty() ? "none" : Joined(done)) +
                     " (" + (fs::path(a.output) / "progress.json").string() + "); add --resume to continue");
    throw;
  }
  progress.Finish();
  eval::Table1ReportContext context{a.command, world.name()};
  eval::WriteTable1Report(result, context, a.output);
  checkpoint.MarkReportWritten();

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
  if (!result.resumed_stages.empty()) {
    std::cout << "  resumed: " << Joined(result.resumed_stages) << " loaded from the checkpoint\n";
  }
  for (const eval::KeptRawlog& r : result.rawlogs) {
    std::cout << "  rawlog: " << r.path << " (" << r.entries << " entries, " << FormatFixed(r.bytes / 1e6, 1)
              << " MB; " << r.image_files << " images, " << FormatFixed(r.image_bytes / 1e6, 1) << " MB in "
              << r.images_dir << ")\n";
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
  ctx.Writes(AddOutputOption(*cmd, args->output,
                             "Output folder (report.md, table1.csv, summary.json, PNGs; progress.json and "
                             "checkpoint/ as stages finish); must be new or empty unless --resume",
                             true));
  cmd->add_flag("--resume", args->resume,
                "Continue the run recorded in the output folder's progress.json after its last completed stage "
                "(same settings and input files)");
  cmd->add_flag("--keep-rawlogs", args->keep_rawlogs,
                "Also write the runs as rawlogs: <output>/rawlogs/train, next_day, far_day.rawlog, images "
                "external in <name>_Images (JPEG, as streamed), gzip level 1");
  // Hidden test hook (tests/e2e/test_table1_resume_cli.cpp): raise SIGTERM
  // once the named stage is saved, to test --resume deterministically.
  cmd->add_option("--stop-after", args->stop_after, "")
      ->check(CLI::IsMember({"training", "next_day", "far_day"}))
      ->group("");
  ctx.Reads(cmd->get_option("--world"));
  cmd->callback([args, &ctx, cmd] {
    args->command = "evermap experiment table1";
    for (const CLI::Option* o : cmd->get_options()) {
      if (o->count() == 0 || o->get_name() == "--help" || o->get_name() == "--resume" ||
          o->get_name() == "--stop-after") {
        continue;
      }
      args->command += " " + o->get_name();
      if (o->get_expected_min() > 0) args->command += " " + o->as<std::string>();
    }
    RunTable1(*args, ctx);
  });
}

}  // namespace evermap::app
