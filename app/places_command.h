// `evermap places build | predict | localise | info`: spectral image
// feature places of a site (modules/temporal feature_place*.h). Wiring only.
#pragma once

#include <CLI/CLI.hpp>

#include "app_context.h"

namespace evermap::app {

void AddPlacesCommands(CLI::App& root, AppContext& ctx);

}  // namespace evermap::app
