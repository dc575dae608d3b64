#include "app_context.h"

#include "evermap/core/output_policy.h"
#include "evermap/core/progress.h"
#include "evermap/map/map_bundle.h"

namespace evermap::app {

bool AppContext::ShowProgress() const { return !quiet && StderrIsTerminal(); }

CLI::Option* AppContext::Reads(CLI::Option* option) {
  declared_files_.emplace_back(option, FileRole::kInput);
  return option;
}

CLI::Option* AppContext::Writes(CLI::Option* option) {
  declared_files_.emplace_back(option, FileRole::kOutput);
  return option;
}

CLI::Option* AppContext::OwnsBundle(CLI::Option* option) {
  declared_files_.emplace_back(option, FileRole::kOwnedBundle);
  return option;
}

void AppContext::CheckDeclaredFiles() const {
  // Only the options given on this command line (those of the one
  // subcommand that runs); defaults and other subcommands' options have no
  // results.
  CommandFiles files;
  for (const auto& [option, role] : declared_files_) {
    if (option->count() == 0) continue;
    const std::string name = option->get_name();
    for (const std::string& path : option->results()) {
      switch (role) {
        case FileRole::kInput:
          files.AddInput(name, path);
          break;
        case FileRole::kOutput:
          files.AddOutput(name, path);
          break;
        case FileRole::kOwnedBundle:
          files.AddOwnedDirectory(name, path);
          break;
      }
    }
  }
  files.Check([](const std::string& dir) -> std::optional<std::string> {
    if (!map::IsBundleDirectory(dir)) return std::nullopt;
    return "the map bundle " + dir + " (only `map build` and `map update` write into a bundle)";
  });
}

CLI::Option* AddIniOption(CLI::App& cmd, std::string& path, const std::string& what) {
  return cmd.add_option("--ini", path, "INI configuration file (" + what + ")")->type_name("FILE");
}

void AddJsonFlag(CLI::App& cmd, bool& json) {
  cmd.add_flag("--json", json, "Print the result as JSON instead of text");
}

CLI::Option* AddOutputOption(CLI::App& cmd, std::string& path, const std::string& what, bool required) {
  auto* opt = cmd.add_option("-o,--output", path, what)->type_name("FILE");
  if (required) opt->required();
  return opt;
}

}  // namespace evermap::app
