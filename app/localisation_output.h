// Console output shared by the place-recognition commands (`temporal
// localise`, `places localise`): one line per trial and the error rate per
// order, in one format for both modalities.
#pragma once

#include <string>

#include "evermap/eval/temporal_localisation.h"

namespace evermap::app {

// "<stamp> order <k>: <chosen> (truth <t>, ok|WRONG) d = <d0> <d1> ...",
// each score with `decimals` decimals (the truth part only with a label).
std::string TrialLine(const eval::LocalisationTrial& trial, int decimals);

// "error rate per order over <n> frames:" and one line per order.
void PrintErrorRates(const eval::TemporalLocalisationReport& report);

}  // namespace evermap::app
