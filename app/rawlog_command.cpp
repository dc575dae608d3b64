// `evermap rawlog ...`: commands on MRPT rawlog files.
#include <cstdio>
#include <iostream>
#include <memory>

#include "app_context.h"
#include "evermap/core/atomic_file.h"
#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "evermap/core/options_file.h"
#include "evermap/core/progress.h"
#include "evermap/io/rawlog_scan.h"
#include "evermap/io/rawlog_summary.h"
#include "rawlog_report.h"

namespace evermap::app {
namespace {

struct InfoArgs {
  std::string rawlog;
  std::string ini;
  std::string output;
  bool json = false;
};

io::RawlogScanOptions LoadScanOptions(const std::string& ini_path) {
  io::RawlogScanOptions options;
  config::OptionsFile(ini_path).Read("rawlog_reader", options).Finish();
  return options;
}

void RunInfo(const InfoArgs& args, AppContext& ctx) {
  const io::RawlogScanOptions options = LoadScanOptions(args.ini);
  io::RawlogSummary summary;
  ProgressLine progress("rawlog", 0, ctx.ShowProgress(), "entries");
  const io::ScanOutcome outcome =
      io::ScanRawlog(args.rawlog, options, [&](const io::EntryInfo& entry) {
        summary.Add(entry);
        progress.Update(entry.index + 1);
      });
  progress.Finish();

  const std::string report = args.json
                                 ? RawlogReportJson(args.rawlog, outcome, summary).dump(2) + "\n"
                                 : RawlogReportText(args.rawlog, outcome, summary);
  if (args.output.empty()) {
    std::cout << report << std::flush;
  } else {
    WriteFileAtomically(args.output, report);
    ctx.logger.Info("report written to " + args.output);
  }
  if (outcome.status != io::ScanStatus::kClean) {
    std::fprintf(stderr, "evermap: error: %s\n", outcome.message.c_str());
    ctx.exit_code = static_cast<int>(ExitCode::kRuntimeError);
  }
}

}  // namespace

void AddRawlogCommands(CLI::App& root, AppContext& ctx) {
  auto* group = root.add_subcommand("rawlog", "Inspect MRPT rawlog files");
  group->require_subcommand(1);

  auto args = std::make_shared<InfoArgs>();
  auto* info = group->add_subcommand(
      "info",
      "Decode every entry of a rawlog (either format, gzip or not) and report its contents; "
      "exit 1 if it is truncated or corrupt, naming the entry and byte offset");
  ctx.Reads(info->add_option("FILE", args->rawlog, "Rawlog file")->required()->type_name("FILE"));
  ctx.Reads(AddIniOption(*info, args->ini, "[rawlog_reader] section, e.g. ini/rawlog.ini"));
  AddJsonFlag(*info, args->json);
  ctx.Writes(AddOutputOption(*info, args->output, "Write the report to this file instead of stdout", false));
  info->callback([args, &ctx] { RunInfo(*args, ctx); });
}

}  // namespace evermap::app
