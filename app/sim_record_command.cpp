// `evermap sim record`: a simulated run written as a standard MRPT rawlog.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include <mrpt/obs/CObservation.h>

#include "app_context.h"
#include "evermap/core/error.h"
#include "evermap/core/progress.h"
#include "evermap/io/rawlog_writer.h"
#include "sim_common.h"

namespace evermap::app {
namespace {

struct RecordArgs {
  std::string world = "office";
  std::string scenario;
  std::string start;
  int days = 1;
  std::string ini;
  std::string output;
  bool json = false;
};

void RunRecord(const RecordArgs& a, AppContext& ctx) {
  const auto scenario = sim::ParseScenario(a.scenario);
  if (!scenario) throw UsageError("--scenario " + a.scenario + ": expected teach, route or patrol");
  const sim::World world = LoadWorldArg(a.world);
  const SimConfig config = LoadSimConfig(a.ini);
  const sim::RecordRequest request{*scenario, ParseIsoUtc(a.start), a.days};

  const auto wall_start = std::chrono::steady_clock::now();
  io::RawlogWriter writer(a.output);
  RawlogSink sink(writer);
  ProgressLine progress("sim record", 1000, ctx.ShowProgress(), "permille");
  const sim::RecordSummary summary = sim::Record(world, config.rig, config.record, request, sink,
                                                 [&](double f) { progress.Update(static_cast<uint64_t>(f * 1000)); });
  progress.Finish();
  writer.Commit();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  nlohmann::json collisions = nlohmann::json::array();
  for (const sim::Collision& c : summary.collisions) {
    collisions.push_back({{"time_s", c.time_s},
                          {"x", c.pose.x()},
                          {"y", c.pose.y()},
                          {"object", world.ObjectName(c.object_id)}});
  }
  nlohmann::json j = {{"rawlog", a.output},
                      {"scenario", a.scenario},
                      {"world", world.name()},
                      {"observations", summary.observations},
                      {"by_label", summary.observations_by_label},
                      {"runs", summary.runs},
                      {"distance_m", summary.distance_m},
                      {"first", FormatIsoUtc(summary.first)},
                      {"last", FormatIsoUtc(summary.last)},
                      {"bytes", writer.bytes_written()},
                      {"collisions", collisions},
                      {"wall_s", wall_s}};
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    char line[256];
    std::snprintf(line, sizeof(line), "wrote %s: %llu observations, %.1f MB, %s .. %s, %.1f s\n", a.output.c_str(),
                  static_cast<unsigned long long>(summary.observations), writer.bytes_written() / 1e6,
                  FormatIsoUtc(summary.first).c_str(), FormatIsoUtc(summary.last).c_str(), wall_s);
    std::cout << line;
    for (const auto& [label, count] : summary.observations_by_label) {
      std::cout << "  " << label << ": " << count << "\n";
    }
    if (*scenario == sim::Scenario::kPatrol) {
      std::cout << "  visits: " << summary.runs << "\n";
    } else {
      std::snprintf(line, sizeof(line), "  drives: %d, %.1f m driven\n", summary.runs, summary.distance_m);
      std::cout << line;
    }
    for (const auto& c : collisions) std::cout << "  COLLISION: " << c.dump() << "\n";
  }
  if (!summary.collisions.empty()) {
    ctx.logger.Error(std::to_string(summary.collisions.size()) + " collision(s) during the recording");
    ctx.exit_code = static_cast<int>(ExitCode::kRuntimeError);
  }
}

}  // namespace

void AddSimRecordCommand(CLI::App& sim, AppContext& ctx) {
  auto args = std::make_shared<RecordArgs>();
  auto* cmd = sim.add_subcommand("record", "Record a simulated run as an MRPT rawlog");
  ctx.Reads(cmd->add_option("--world", args->world, "World file, or a name N for ini/worlds/N.ini")
                ->capture_default_str()
                ->type_name("W"));
  cmd->add_option("--scenario", args->scenario, "teach (one operator-driven loop), route (one loop a day), "
                                                "patrol (the places every patrol period)")
      ->required()
      ->check(CLI::IsMember({"teach", "route", "patrol"}));
  cmd->add_option("--start", args->start, "Start time, UTC (e.g. 2026-11-02T08:00)")->required()->type_name("TIME");
  cmd->add_option("--days", args->days, "Days to record (route, patrol)")->capture_default_str();
  ctx.Reads(AddIniOption(*cmd, args->ini, "[sim_*] sections; default: built-in values as in ini/sim.ini"));
  ctx.Writes(AddOutputOption(*cmd, args->output, "Rawlog to write", true));
  AddJsonFlag(*cmd, args->json);
  cmd->callback([args, &ctx] { RunRecord(*args, ctx); });
}

}  // namespace evermap::app
