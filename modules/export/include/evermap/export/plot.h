// Line / marker plots as PNG for experiment reports (no Python needed),
// drawn with OpenCV in the legend font of every export. OpenCV stays inside
// the implementation files.
//
// A plot is a white image with an axis frame, "nice" ticks (NiceTicks) with
// labels and a light grid, the shaded x bands behind the data, then the
// series in order (anti-aliased lines, small filled circles as markers,
// error bars as vertical lines with 9 px wide caps), the axis labels, the title
// and a legend box listing the labelled series and bands, inside the frame
// at the corner (top right, top left, bottom right, bottom left, first of
// the least covered) where it hides the fewest data pixels. Data outside the
// axis ranges is clipped to the frame. Same input -> same bytes.
//
// Failure: std::invalid_argument whose message names the series (index and
// label), the panel or the option field, for: x / y / y_error of different
// lengths, a negative error, a thickness outside [1, 20], an invalid
// PlotOptions (Validate), an axis range that is not finite or is narrower
// than 1e-12 of its magnitude (NiceTicks). Non-finite x or y is a gap (the line breaks there,
// no marker); a non-finite error draws no bar. A plot without one finite
// point draws empty axes over [0, 1] x [0, 1] (or the explicit ranges).
// Write* write atomically (core/atomic_file.h) and throw IoError.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace evermap::exporting {

struct PlotSeries {
  std::string label;              // legend entry ("" = not in the legend)
  std::vector<double> x, y;       // same length; a non-finite x or y is a gap
  std::vector<double> y_error;    // empty, or same length: bars y - e .. y + e (e >= 0)
  std::array<uint8_t, 3> rgb = {31, 119, 180};
  enum class Style { kLine, kMarkers, kLineAndMarkers } style = Style::kLineAndMarkers;
  int thickness = 2;              // line width in pixels, [1, 20]; markers have radius thickness + 1
};

// A shaded span of x (e.g. "parcel on the path"), full height of the frame,
// drawn behind the grid and the data, clipped to the x range. Labelled bands
// get a swatch in the legend, after the series.
struct PlotBand {
  double x_from = 0.0, x_to = 0.0;  // finite, x_from <= x_to
  std::string label;
  std::array<uint8_t, 3> rgb = {255, 230, 200};
};

struct PlotOptions {
  std::string title, x_label, y_label;  // "" = none (and no room kept for it)
  int width = 900, height = 480;        // pixels, [200, 8000] x [150, 8000]
  // Axis ranges. A missing end comes from the finite data (y including the
  // error bars) plus 5 % of the span on each side; y is first widened to
  // include 0 if include_zero, and an end that 0 bounds stays at 0 (all
  // y >= 0: y_min = 0; all y <= 0: y_max = 0). Bands do not widen x. A
  // single value v spans v +- 10 % |v| (0: [0, 1]). An explicit end must be
  // finite; with the other end from the data, the pair must still be
  // ordered, else std::invalid_argument at rendering.
  std::optional<double> x_min, x_max, y_min, y_max;
  bool include_zero = true;
  std::vector<PlotBand> bands;

  // The first violated rule as "PlotOptions.<field> = <value>: <rule>", or
  // nullopt if valid.
  std::optional<std::string> Validate() const;
};

// Ticks on multiples of a step of 1, 2 or 5 x 10^k: the smallest such step
// for which the ticks from the last multiple <= lo to the first >= hi are at
// most `max_ticks`; they are returned in order, each the decimal value
// k * step rounded once (0.6, not 0.6000000000000001). E.g. [0, 1], 8 ->
// 0, 0.2, ..., 1; [3, 147], 8 -> 0, 50, 100, 150. std::invalid_argument
// unless lo < hi, both finite with a finite span of at least 1e-12 of their
// magnitude, and max_ticks >= 3 (a range around 0 always needs -s, 0, s).
std::vector<double> NiceTicks(double lo, double hi, int max_ticks);

// Where a plot's data lands, as RenderPlotPng draws it: the axis frame lines
// are the pixel columns `left` and `right` and rows `top` and `bottom`;
// x_min maps to column `left`, x_max to `right`, y_min to row `bottom`, y_max
// to `top`, linearly (pixel centres). The ticks drawn are the multiples
// inside the range of the smallest nice step (as NiceTicks) that gives at
// most 8 of them (then at least 3) and keeps their labels apart; on a small
// panel that can mean fewer.
struct PlotLayout {
  int left = 0, top = 0, right = 0, bottom = 0;
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;
  std::vector<double> x_ticks, y_ticks;
  double ToPixelX(double x) const;
  double ToPixelY(double y) const;
};
// The layout RenderPlotPng uses for these inputs; throws as it does.
PlotLayout ComputePlotLayout(const std::vector<PlotSeries>& series, const PlotOptions& options);

// The plot as a PNG of options.width x options.height.
std::vector<uint8_t> RenderPlotPng(const std::vector<PlotSeries>& series, const PlotOptions& options);
void WritePlotPng(const std::string& path, const std::vector<PlotSeries>& series, const PlotOptions& options);

// Small multiples: each panel a plot of its own (its options give its size),
// laid out row by row in min(columns, panels) columns, every cell as large as
// the largest panel (a smaller panel sits in its cell's top left, white
// around it). One PNG of columns x cell width by rows x cell height.
// std::invalid_argument for no panel or columns < 1, or naming "panel <i>"
// for a panel's error.
struct PlotPanel {
  std::vector<PlotSeries> series;
  PlotOptions options;
};
std::vector<uint8_t> RenderPlotGridPng(const std::vector<PlotPanel>& panels, int columns);
void WritePlotGridPng(const std::string& path, const std::vector<PlotPanel>& panels, int columns);

}  // namespace evermap::exporting
