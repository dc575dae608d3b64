// State shared by every `evermap` subcommand: the global flags and the
// logger built from them. Subcommands only wire options to modules.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <utility>
#include <vector>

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
  // Called once the command line is parsed, before the command runs.
  void ApplyFlags() {
    logger.set_level(LogLevelFromFlags(verbose, quiet));
    CheckDeclaredFiles();
  }

  // The output policy (core/output_policy.h). Each command declares its
  // path options once, where it adds them: Reads (inputs), Writes (output
  // files) and OwnsBundle (a map bundle it builds or updates, also read).
  // Each returns its argument. Once the command line is parsed, the declared
  // options that were given are checked together (CheckDeclaredFiles): an
  // output that is the same file as an input, or lies inside a map bundle
  // the command does not own, is a UsageError (exit 2) before any work.
  CLI::Option* Reads(CLI::Option* option);
  CLI::Option* Writes(CLI::Option* option);
  CLI::Option* OwnsBundle(CLI::Option* option);
  void CheckDeclaredFiles() const;

 private:
  enum class FileRole { kInput, kOutput, kOwnedBundle };
  std::vector<std::pair<CLI::Option*, FileRole>> declared_files_;
};

// Flags several subcommands share, with the same names and help everywhere.
// (AddIniOption and AddOutputOption return the option for AppContext::Reads
// and ::Writes.)
CLI::Option* AddIniOption(CLI::App& cmd, std::string& path, const std::string& what);
void AddJsonFlag(CLI::App& cmd, bool& json);
CLI::Option* AddOutputOption(CLI::App& cmd, std::string& path, const std::string& what, bool required);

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
