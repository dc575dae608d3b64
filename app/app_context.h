// State shared by every `evermap` subcommand: the global flags and the
// logger built from them. Subcommands only wire options to modules.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "evermap/core/logging.h"

namespace evermap::app {

struct AppContext {
  int verbose = 0;     // -v, -vv
  bool quiet = false;  // --quiet
  Logger logger;
  // Set by a command that finished with a reported (not thrown) failure.
  int exit_code = 0;

  // Progress lines only on a terminal and when not --quiet.
  bool ShowProgress() const;
  // Called once the command line is parsed.
  void ApplyFlags() { logger.set_level(LogLevelFromFlags(verbose, quiet)); }
};

// Flags several subcommands share, with the same names and help everywhere.
void AddIniOption(CLI::App& cmd, std::string& path, const std::string& what);
void AddJsonFlag(CLI::App& cmd, bool& json);
void AddOutputOption(CLI::App& cmd, std::string& path, const std::string& what, bool required);

// Subcommand groups, one file each.
void AddRawlogCommands(CLI::App& root, AppContext& ctx);
void AddSpectralCommands(CLI::App& root, AppContext& ctx);
void AddVisionCommands(CLI::App& root, AppContext& ctx);
void AddSimCommands(CLI::App& root, AppContext& ctx);
void AddMapCommands(CLI::App& root, AppContext& ctx);
void AddLocaliseCommands(CLI::App& root, AppContext& ctx);
void AddTemporalCommands(CLI::App& root, AppContext& ctx);
void AddNavigationCommands(CLI::App& root, AppContext& ctx);  // navigate, heading
void AddExperimentCommands(CLI::App& root, AppContext& ctx);  // experiment episodic

}  // namespace evermap::app
