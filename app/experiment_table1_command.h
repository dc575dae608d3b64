// `evermap experiment table1`: Krajník et al.'s Table I in the simulated
// office (eval/table1_experiment.h, eval/table1_report.h). Wiring only.
#pragma once

#include <CLI/CLI.hpp>

#include "app_context.h"

namespace evermap::app {

// Adds `table1` to the `experiment` subcommand.
void AddTable1Command(CLI::App& experiment, AppContext& ctx);

}  // namespace evermap::app
