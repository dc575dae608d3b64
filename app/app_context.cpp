#include "app_context.h"

#include "evermap/core/progress.h"

namespace evermap::app {

bool AppContext::ShowProgress() const { return !quiet && StderrIsTerminal(); }

void AddIniOption(CLI::App& cmd, std::string& path, const std::string& what) {
  cmd.add_option("--ini", path, "INI configuration file (" + what + ")")->type_name("FILE");
}

void AddJsonFlag(CLI::App& cmd, bool& json) {
  cmd.add_flag("--json", json, "Print the result as JSON instead of text");
}

void AddOutputOption(CLI::App& cmd, std::string& path, const std::string& what, bool required) {
  auto* opt = cmd.add_option("-o,--output", path, what)->type_name("FILE");
  if (required) opt->required();
}

}  // namespace evermap::app
