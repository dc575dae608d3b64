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
  std::string images = "embedded";
  std::string image_format;
  int jpeg_quality = 0;  // 0: the rig's jpeg_quality
  int gzip = 0;
  bool json = false;
};

// The writer's options from the flags; UsageError for flags that do not
// apply (an image format with embedded images).
io::RawlogWriterOptions WriterOptions(const RecordArgs& a, const sim::RigOptions& rig) {
  io::RawlogWriterOptions o;
  o.images = *io::ParseImageStorage(a.images);  // checked by CLI11
  if (o.images == io::ImageStorage::kEmbedded && (!a.image_format.empty() || a.jpeg_quality != 0)) {
    throw UsageError("--image-format and --jpeg-quality apply to --images external (embedded colour images are "
                     "JPEG at the rig's jpeg_quality, as MRPT serialises them)");
  }
  if (!a.image_format.empty()) o.image_format = *io::ParseExternalImageFormat(a.image_format);
  o.jpeg_quality = a.jpeg_quality != 0 ? a.jpeg_quality : rig.panorama.jpeg_quality;
  o.gzip_level = a.gzip;
  if (auto e = o.Validate()) throw UsageError("sim record: " + *e);
  return o;
}

void RunRecord(const RecordArgs& a, AppContext& ctx) {
  const auto scenario = sim::ParseScenario(a.scenario);
  if (!scenario) throw UsageError("--scenario " + a.scenario + ": expected teach, route or patrol");
  const sim::World world = LoadWorldArg(a.world);
  const SimConfig config = LoadSimConfig(a.ini);
  const sim::RecordRequest request{*scenario, ParseIsoUtc(a.start), a.days};

  const auto wall_start = std::chrono::steady_clock::now();
  io::RawlogWriter writer(a.output, WriterOptions(a, config.rig));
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
  if (!writer.images_dir().empty()) {
    j["images_dir"] = writer.images_dir();
    j["image_files"] = writer.image_files();
    j["image_bytes"] = writer.image_bytes();
  }
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    char line[256];
    std::snprintf(line, sizeof(line), "wrote %s: %llu observations, %.1f MB, %s .. %s, %.1f s\n", a.output.c_str(),
                  static_cast<unsigned long long>(summary.observations), writer.bytes_written() / 1e6,
                  FormatIsoUtc(summary.first).c_str(), FormatIsoUtc(summary.last).c_str(), wall_s);
    std::cout << line;
    if (!writer.images_dir().empty()) {
      std::snprintf(line, sizeof(line), "  images: %llu files, %.1f MB in %s\n",
                    static_cast<unsigned long long>(writer.image_files()), writer.image_bytes() / 1e6,
                    writer.images_dir().c_str());
      std::cout << line;
    }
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
  cmd->add_option("--images", args->images,
                  "embedded (in the rawlog) or external (image files in <rawlog stem>_Images beside it, as "
                  "rawlog-grabber stores them; never replaces an existing rawlog or images folder)")
      ->capture_default_str()
      ->check(CLI::IsMember({"embedded", "external"}));
  cmd->add_option("--image-format", args->image_format, "External image files: png (default, lossless) or jpg")
      ->check(CLI::IsMember({"png", "jpg"}));
  cmd->add_option("--jpeg-quality", args->jpeg_quality,
                  "External jpg quality 1..100 (default: the rig's jpeg_quality, so the files hold the JPEG an "
                  "embedded image would)")
      ->check(CLI::Range(1, 100))
      ->type_name("Q");
  cmd->add_option("--gzip", args->gzip, "gzip level of the rawlog, 0 (plain) .. 9")
      ->capture_default_str()
      ->check(CLI::Range(0, 9))
      ->type_name("LEVEL");
  AddJsonFlag(*cmd, args->json);
  cmd->callback([args, &ctx] { RunRecord(*args, ctx); });
}

}  // namespace evermap::app
