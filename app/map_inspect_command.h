// `evermap map info | export`: inspecting a map bundle. The `map` command
// itself (and build / update) lives in map_command.cpp, which calls this.
#pragma once

#include <CLI/CLI.hpp>

#include "app_context.h"

namespace evermap::app {

// Adds `info` and `export` to the `map` subcommand.
void AddMapInspectCommands(CLI::App& map_command, AppContext& ctx);

}  // namespace evermap::app
