// `evermap live`: live operation through MRPT's hardware drivers
// (modules/io live_source.h). Wiring only.
#pragma once

#include <CLI/CLI.hpp>

#include "app_context.h"

namespace evermap::app {

void AddLiveCommands(CLI::App& root, AppContext& ctx);

}  // namespace evermap::app
