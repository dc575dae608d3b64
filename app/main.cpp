// The `evermap` command line: parses flags, runs one subcommand, and maps
// errors to exit codes (0 ok, 1 runtime/data error, 2 usage error; 130/143
// when SIGINT/SIGTERM ended it, after removing its temporary files). A
// failed write to stdout or stderr (a full disk, a closed pipe: SIGPIPE is
// ignored so that it shows as EPIPE) turns exit 0 into exit 1.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>

#include "app_context.h"
#include "live_command.h"
#include "places_command.h"
#include "evermap/core/error.h"
#include "evermap/core/signal_cleanup.h"
#include "evermap/core/std_streams.h"
#include "evermap/sim/sim_sensor.h"

#ifndef EVERMAP_VERSION
#define EVERMAP_VERSION "unknown"
#endif

namespace {

using evermap::ExitCode;

int Code(ExitCode c) { return static_cast<int>(c); }

// `evermap help [command...]`: the help of the named (sub)command.
void AddHelpCommand(CLI::App& root) {
  auto* help = root.add_subcommand("help", "Show help for evermap or one of its commands");
  auto words = std::make_shared<std::vector<std::string>>();  // owned by the callback
  help->add_option("command", *words, "Command path, e.g. `rawlog info`");
  help->callback([&root, words] {
    CLI::App* target = &root;
    std::string path = root.get_name();
    for (const std::string& w : *words) {
      CLI::App* next = nullptr;
      try {
        next = target->get_subcommand(w);
      } catch (const CLI::OptionNotFound&) {
      }
      if (next == nullptr) throw evermap::UsageError("unknown command \"" + w + "\"");
      target = next;
      path += " " + w;
    }
    // Format directly: App::help() would describe the selected `help` command.
    std::cout << target->get_formatter()->make_help(target, path, CLI::AppFormatMode::Normal);
  });
}

int RunEvermap(int argc, char** argv) {
  // The simulator as an MRPT driver (CEvermapSimSensor), so every --live
  // rawlog-grabber INI can name it (Debian links --as-needed: registered
  // explicitly, not by a static initialiser).
  evermap::sim::RegisterSimSensorDriver();
  evermap::app::AppContext ctx;
  CLI::App root(
      "evermap: long-term mapping, localisation and navigation for service robots in changing "
      "offices (adaptive spherical views + spectral maps, on MRPT)",
      "evermap");
  root.set_version_flag("--version", "evermap " EVERMAP_VERSION);
  root.add_flag("-v,--verbose", ctx.verbose, "More log output (-v info, -vv debug)");
  root.add_flag("--quiet", ctx.quiet, "Only errors; no progress line");
  root.require_subcommand(1);
  root.fallthrough();
  root.parse_complete_callback([&ctx] { ctx.ApplyFlags(); });

  AddHelpCommand(root);
  evermap::app::AddRawlogCommands(root, ctx);
  evermap::app::AddSpectralCommands(root, ctx);
  evermap::app::AddVisionCommands(root, ctx);
  evermap::app::AddSimCommands(root, ctx);
  evermap::app::AddMapCommands(root, ctx);
  evermap::app::AddLocaliseCommands(root, ctx);
  evermap::app::AddLiveCommands(root, ctx);
  evermap::app::AddTemporalCommands(root, ctx);
  evermap::app::AddPlacesCommands(root, ctx);
  evermap::app::AddNavigationCommands(root, ctx);
  evermap::app::AddExperimentCommands(root, ctx);

  try {
    root.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return root.exit(e);
  } catch (const CLI::ParseError& e) {
    root.exit(e);
    return Code(ExitCode::kUsageError);
  } catch (const evermap::UsageError& e) {
    std::fprintf(stderr, "evermap: %s\n", e.what());
    return Code(ExitCode::kUsageError);
  } catch (const evermap::Error& e) {
    std::fprintf(stderr, "evermap: error: %s\n", e.what());
    return Code(ExitCode::kRuntimeError);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "evermap: internal error: %s\n", e.what());
    return Code(ExitCode::kRuntimeError);
  }
  return ctx.exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  evermap::InstallSignalCleanup();
  std::signal(SIGPIPE, SIG_IGN);
  const int code = RunEvermap(argc, argv);
  if (const auto problem = evermap::FlushStandardStreams()) {
    std::fprintf(stderr, "evermap: error: %s\n", problem->c_str());
    return code == 0 ? Code(ExitCode::kRuntimeError) : code;
  }
  return code;
}
