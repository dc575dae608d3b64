#include "localisation_output.h"

#include <iostream>

#include "evermap/core/text.h"
#include "evermap/core/time.h"

namespace evermap::app {

std::string TrialLine(const eval::LocalisationTrial& t, int decimals) {
  std::string line = FormatIsoUtc(t.stamp) + " order " + std::to_string(t.order) + ": " + t.chosen;
  if (!t.truth.empty()) line += std::string(" (truth ") + t.truth + (t.correct() ? ", ok)" : ", WRONG)");
  line += " d =";
  for (const double d : t.distances) line += " " + FormatFixed(d, decimals);
  return line;
}

void PrintErrorRates(const eval::TemporalLocalisationReport& report) {
  std::cout << "error rate per order over " << report.frames << " frames:\n";
  for (const eval::OrderErrors& e : report.per_order) {
    if (e.labelled == 0) {
      std::cout << "  order " << e.order << ": no labelled frames\n";
    } else {
      std::cout << "  order " << e.order << ": " << e.errors << "/" << e.labelled << " = " << FormatFixed(e.rate(), 3)
                << "\n";
    }
  }
}

}  // namespace evermap::app
