// Plot contract checks, axis ranges and the pixel layout (plot.h).
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "evermap/export/plot.h"
#include "legend.h"
#include "plot_internal.h"

namespace evermap::exporting {
namespace {

std::string Number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

std::optional<std::string> CheckPair(const std::optional<double>& lo, const std::optional<double>& hi,
                                     const char* lo_name, const char* hi_name) {
  for (const auto& [value, name] : {std::pair{lo, lo_name}, {hi, hi_name}}) {
    if (value && !std::isfinite(*value)) return std::string("PlotOptions.") + name + " = " + Number(*value) + ": must be finite";
  }
  if (lo && hi && !(*lo < *hi)) {
    return std::string("PlotOptions.") + lo_name + " = " + Number(*lo) + ": must be below " + hi_name + " = " +
           Number(*hi);
  }
  return std::nullopt;
}

// Min and max of the values added, if any.
struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void Add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool Empty() const { return lo > hi; }
};

// The axis range of the contract (PlotOptions' comment) for data `extent`.
std::pair<double, double> AxisRange(const Extent& extent, const std::optional<double>& min,
                                    const std::optional<double>& max, bool include_zero, const char* axis) {
  double lo = 0.0, hi = 1.0;
  if (!extent.Empty()) {
    lo = include_zero ? std::min(extent.lo, 0.0) : extent.lo;
    hi = include_zero ? std::max(extent.hi, 0.0) : extent.hi;
    const double magnitude = std::max(std::abs(lo), std::abs(hi));
    if (hi - lo <= 1e-9 * magnitude || magnitude == 0.0) {  // a single value
      if (magnitude == 0.0) {
        lo = 0.0, hi = 1.0;
      } else {
        lo -= 0.1 * magnitude, hi += 0.1 * magnitude;
      }
    } else {
      const double margin = 0.05 * (hi - lo);
      if (!(include_zero && extent.lo >= 0.0)) lo -= margin;
      if (!(include_zero && extent.hi <= 0.0)) hi += margin;
    }
  }
  if (min) lo = *min;
  if (max) hi = *max;
  if (!(lo < hi)) {
    throw std::invalid_argument(std::string("PlotOptions.") + axis + "_min / " + axis + "_max: the range [" +
                                Number(lo) + ", " + Number(hi) + "] (one end from the data) is empty; set both ends");
  }
  return {lo, hi};
}

// The ticks of at most 8 inside [lo, hi] whose labels keep 10 px apart (x) or
// that are 22 px apart (y) on `length_px` pixels (fewer, wider ones if not).
std::vector<double> FittingTicks(double lo, double hi, double length_px, bool horizontal) {
  std::vector<double> ticks;
  for (int max_ticks = 8; max_ticks >= 2; --max_ticks) {
    ticks = plot::TicksWithin(lo, hi, max_ticks);
    if (ticks.size() < 2) return ticks;
    int label_px = 16;  // a vertical label's height with room
    if (horizontal) {
      for (double t : ticks) label_px = std::max(label_px, plot::MeasureText(plot::TickLabel(t, ticks)).width + 4);
    }
    if ((ticks[1] - ticks[0]) / (hi - lo) * length_px >= label_px + 6) return ticks;
  }
  return ticks;
}

}  // namespace

std::optional<std::string> PlotOptions::Validate() const {
  if (width < 200 || width > 8000) return "PlotOptions.width = " + std::to_string(width) + ": must be in [200, 8000]";
  if (height < 150 || height > 8000) {
    return "PlotOptions.height = " + std::to_string(height) + ": must be in [150, 8000]";
  }
  if (auto error = CheckPair(x_min, x_max, "x_min", "x_max")) return error;
  if (auto error = CheckPair(y_min, y_max, "y_min", "y_max")) return error;
  for (size_t i = 0; i < bands.size(); ++i) {
    const std::string name = "PlotOptions.bands[" + std::to_string(i) + "]";
    if (!std::isfinite(bands[i].x_from) || !std::isfinite(bands[i].x_to)) {
      return name + " = [" + Number(bands[i].x_from) + ", " + Number(bands[i].x_to) + "]: must be finite";
    }
    if (bands[i].x_from > bands[i].x_to) {
      return name + ".x_from = " + Number(bands[i].x_from) + ": must not exceed x_to = " + Number(bands[i].x_to);
    }
  }
  return std::nullopt;
}

double PlotLayout::ToPixelX(double x) const { return left + (x - x_min) / (x_max - x_min) * (right - left); }
double PlotLayout::ToPixelY(double y) const { return bottom - (y - y_min) / (y_max - y_min) * (bottom - top); }

PlotLayout ComputePlotLayout(const std::vector<PlotSeries>& series, const PlotOptions& options) {
  if (auto error = options.Validate()) throw std::invalid_argument(*error);
  plot::ValidateSeries(series);
  Extent xs, ys;
  for (const PlotSeries& s : series) {
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      xs.Add(s.x[i]);
      ys.Add(s.y[i]);
      if (!s.y_error.empty() && std::isfinite(s.y_error[i])) {
        ys.Add(s.y[i] - s.y_error[i]);
        ys.Add(s.y[i] + s.y_error[i]);
      }
    }
  }
  PlotLayout layout;
  std::tie(layout.x_min, layout.x_max) = AxisRange(xs, options.x_min, options.x_max, false, "x");
  std::tie(layout.y_min, layout.y_max) = AxisRange(ys, options.y_min, options.y_max, options.include_zero, "y");

  // Rows: title, frame, tick labels, x label. Columns: y label, tick labels, frame, room for the last x label.
  layout.top = options.title.empty() ? 12 : 34;
  layout.bottom = options.height - 1 - (30 + (options.x_label.empty() ? 0 : 20));
  layout.y_ticks = FittingTicks(layout.y_min, layout.y_max, layout.bottom - layout.top, false);
  int y_label_px = 0;
  for (double t : layout.y_ticks) {
    y_label_px = std::max(y_label_px, plot::MeasureText(plot::TickLabel(t, layout.y_ticks)).width);
  }
  layout.left = std::min(8 + (options.y_label.empty() ? 0 : 20) + y_label_px + 8, options.width / 2);
  layout.right = options.width - 1 - 20;
  layout.x_ticks = FittingTicks(layout.x_min, layout.x_max, layout.right - layout.left, true);
  if (!layout.x_ticks.empty()) {
    const int half = plot::MeasureText(plot::TickLabel(layout.x_ticks.back(), layout.x_ticks)).width / 2;
    const double room = options.width - 1 - layout.ToPixelX(layout.x_ticks.back());
    if (room < half + 4) layout.right -= std::min(static_cast<int>(std::ceil(half + 4 - room)), 40);
  }
  return layout;
}

namespace plot {

TextExtent MeasureText(const std::string& text) {
  constexpr int kBaseline = 24;
  cv::Mat scratch(40, 20 + 16 * static_cast<int>(text.size()), CV_8UC3, cv::Scalar(255, 255, 255));
  legend::Text(scratch, text, cv::Point(0, kBaseline), cv::Scalar(0, 0, 0));
  TextExtent extent;
  int top = kBaseline, bottom = kBaseline;
  for (int r = 0; r < scratch.rows; ++r) {
    for (int c = 0; c < scratch.cols; ++c) {
      if (scratch.at<cv::Vec3b>(r, c) == cv::Vec3b(255, 255, 255)) continue;
      extent.width = std::max(extent.width, c + 1);
      top = std::min(top, r);
      bottom = std::max(bottom, r);
    }
  }
  extent.ascent = kBaseline - top;
  extent.descent = bottom - kBaseline;
  return extent;
}

void ValidateSeries(const std::vector<PlotSeries>& series) {
  for (size_t i = 0; i < series.size(); ++i) {
    const PlotSeries& s = series[i];
    const std::string name = "series " + std::to_string(i) + " (\"" + s.label + "\")";
    if (s.x.size() != s.y.size()) {
      throw std::invalid_argument(name + ": x has " + std::to_string(s.x.size()) + " values but y has " +
                                  std::to_string(s.y.size()));
    }
    if (!s.y_error.empty() && s.y_error.size() != s.x.size()) {
      throw std::invalid_argument(name + ": y_error has " + std::to_string(s.y_error.size()) +
                                  " values but x and y have " + std::to_string(s.x.size()));
    }
    for (size_t j = 0; j < s.y_error.size(); ++j) {
      if (s.y_error[j] < 0.0) {
        throw std::invalid_argument(name + ": y_error[" + std::to_string(j) + "] = " + Number(s.y_error[j]) +
                                    ": must be >= 0");
      }
    }
    if (s.thickness < 1 || s.thickness > 20) {
      throw std::invalid_argument(name + ": thickness = " + std::to_string(s.thickness) + ": must be in [1, 20]");
    }
  }
}

}  // namespace plot
}  // namespace evermap::exporting
