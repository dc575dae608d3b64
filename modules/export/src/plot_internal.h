// Pieces shared by the plot implementation files (plot.h). Internal to the
// export module.
#pragma once

#include <string>
#include <vector>

#include "evermap/export/plot.h"

namespace evermap::exporting::plot {

// The ticks of the smallest nice step (as NiceTicks) with at most
// `max_ticks` of its multiples inside [lo, hi] (a 1e-9 span tolerance), those
// multiples in order. Same preconditions as NiceTicks.
std::vector<double> TicksWithin(double lo, double hi, int max_ticks);

// `value` as a tick label with the decimals that the spacing of `ticks`
// needs (0.2 -> 1 decimal, 50 -> none); "%g" style for huge or tiny values.
std::string TickLabel(double value, const std::vector<double>& ticks);

// Extent of `text` in the legend font (legend.h): `width` from the origin
// to the last inked column + 1, `ascent` rows above the baseline, `descent`
// below it. Measured by drawing it, so it follows legend::Text exactly.
struct TextExtent {
  int width = 0, ascent = 0, descent = 0;
};
TextExtent MeasureText(const std::string& text);

// std::invalid_argument naming the series ("series <i> (\"label\")") for
// the contract's violations (plot.h).
void ValidateSeries(const std::vector<PlotSeries>& series);

}  // namespace evermap::exporting::plot
