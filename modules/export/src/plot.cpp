// Plots drawn with OpenCV (plot.h): background, bands, grid, data, frame,
// ticks, labels, legend, in that order.
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "evermap/core/atomic_file.h"
#include "evermap/export/image_file.h"
#include "evermap/export/plot.h"
#include "legend.h"
#include "plot_internal.h"

namespace evermap::exporting {
namespace {

const cv::Scalar kWhite(255, 255, 255);
const cv::Scalar kGrid(232, 232, 232);
const cv::Scalar kFrame(90, 90, 90);
const cv::Scalar kText(20, 20, 20);
constexpr int kShift = 4;  // sub-pixel bits of the anti-aliased primitives

cv::Scalar Bgr(const std::array<uint8_t, 3>& rgb) { return cv::Scalar(rgb[2], rgb[1], rgb[0]); }
cv::Point Fixed(const cv::Point2d& p) {
  return cv::Point(static_cast<int>(std::lround(p.x * (1 << kShift))),
                   static_cast<int>(std::lround(p.y * (1 << kShift))));
}
int Round(double v) { return static_cast<int>(std::lround(v)); }

// Liang-Barsky: clips the segment a-b to `box`; false if nothing is left
// (or an end is not finite).
bool ClipSegment(cv::Point2d& a, cv::Point2d& b, const cv::Rect2d& box) {
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) return false;
  double t0 = 0.0, t1 = 1.0;
  const cv::Point2d d = b - a;
  const std::array<std::pair<double, double>, 4> sides = {
      std::pair{-d.x, a.x - box.x}, {d.x, box.x + box.width - a.x}, {-d.y, a.y - box.y}, {d.y, box.y + box.height - a.y}};
  for (const auto& [p, q] : sides) {
    if (p == 0.0) {
      if (q < 0.0) return false;
    } else if (p < 0.0) {
      t0 = std::max(t0, q / p);
    } else {
      t1 = std::min(t1, q / p);
    }
  }
  if (t0 > t1) return false;
  const cv::Point2d from = a;
  a = from + t0 * d;
  b = from + t1 * d;
  return true;
}

// One series into `roi`, the frame's rectangle (pixel (0, 0) = layout.left, layout.top).
void DrawSeries(cv::Mat& roi, const PlotLayout& layout, const PlotSeries& s) {
  const cv::Scalar colour = Bgr(s.rgb);
  // Primitives are clipped to a slightly larger box before drawing, so far-away points stay exact ints.
  const double pad = 4.0 * s.thickness + 8.0;
  const cv::Rect2d box(-pad, -pad, roi.cols + 2 * pad, roi.rows + 2 * pad);
  auto at = [&](size_t i) {
    return cv::Point2d(layout.ToPixelX(s.x[i]) - layout.left, layout.ToPixelY(s.y[i]) - layout.top);
  };
  auto finite = [&](size_t i) { return std::isfinite(s.x[i]) && std::isfinite(s.y[i]); };
  if (s.style != PlotSeries::Style::kMarkers) {
    for (size_t i = 1; i < s.x.size(); ++i) {
      if (!finite(i - 1) || !finite(i)) continue;
      cv::Point2d a = at(i - 1), b = at(i);
      if (ClipSegment(a, b, box)) cv::line(roi, Fixed(a), Fixed(b), colour, s.thickness, cv::LINE_AA, kShift);
    }
  }
  for (size_t i = 0; i < s.y_error.size(); ++i) {
    if (!finite(i) || !std::isfinite(s.y_error[i])) continue;
    const double x = at(i).x;
    if (x < box.x || x > box.x + box.width) continue;
    const double y_top = layout.ToPixelY(s.y[i] + s.y_error[i]) - layout.top;
    const double y_bottom = layout.ToPixelY(s.y[i] - s.y_error[i]) - layout.top;
    const int column = Round(x);
    const int row_top = Round(std::clamp(y_top, box.y, box.y + box.height));
    const int row_bottom = Round(std::clamp(y_bottom, box.y, box.y + box.height));
    cv::line(roi, cv::Point(column, row_top), cv::Point(column, row_bottom), colour, 1, cv::LINE_8);
    for (const double end : {y_top, y_bottom}) {
      if (end < box.y || end > box.y + box.height) continue;
      cv::line(roi, cv::Point(column - 4, Round(end)), cv::Point(column + 4, Round(end)), colour, 1, cv::LINE_8);
    }
  }
  if (s.style != PlotSeries::Style::kLine) {
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!finite(i) || !at(i).inside(box)) continue;
      cv::circle(roi, Fixed(at(i)), (s.thickness + 1) << kShift, colour, cv::FILLED, cv::LINE_AA, kShift);
    }
  }
}

void DrawAxes(cv::Mat& image, const PlotLayout& layout) {
  cv::rectangle(image, cv::Point(layout.left, layout.top), cv::Point(layout.right, layout.bottom), kFrame, 1);
  for (double t : layout.x_ticks) {
    const int column = Round(layout.ToPixelX(t));
    cv::line(image, cv::Point(column, layout.bottom + 1), cv::Point(column, layout.bottom + 4), kFrame, 1);
    const std::string label = plot::TickLabel(t, layout.x_ticks);
    const plot::TextExtent extent = plot::MeasureText(label);
    legend::Text(image, label, cv::Point(column - extent.width / 2, layout.bottom + 8 + extent.ascent), kText);
  }
  for (double t : layout.y_ticks) {
    const int row = Round(layout.ToPixelY(t));
    cv::line(image, cv::Point(layout.left - 4, row), cv::Point(layout.left - 1, row), kFrame, 1);
    const std::string label = plot::TickLabel(t, layout.y_ticks);
    const plot::TextExtent extent = plot::MeasureText(label);
    legend::Text(image, label, cv::Point(layout.left - 7 - extent.width, row + extent.ascent / 2), kText);
  }
}

// `text` centred on column `centre_x`, its baseline on row `baseline`.
void CentredText(cv::Mat& image, const std::string& text, int centre_x, int baseline) {
  legend::Text(image, text, cv::Point(centre_x - plot::MeasureText(text).width / 2, baseline), kText);
}

// `text` turned 90 degrees counter-clockwise, left edge at column `x`, centred on row `centre_y`.
void VerticalText(cv::Mat& image, const std::string& text, int x, int centre_y) {
  const plot::TextExtent extent = plot::MeasureText(text);
  cv::Mat strip(extent.ascent + extent.descent + 3, extent.width + 2, CV_8UC3, kWhite);
  legend::Text(strip, text, cv::Point(0, extent.ascent + 1), kText);
  cv::Mat turned;
  cv::rotate(strip, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  const cv::Rect target = cv::Rect(x, centre_y - turned.rows / 2, turned.cols, turned.rows) &
                          cv::Rect(0, 0, image.cols, image.rows);
  if (target.empty()) return;
  const cv::Rect source(target.x - x, target.y - (centre_y - turned.rows / 2), target.width, target.height);
  turned(source).copyTo(image(target));
}

// The legend box inside the frame's corner where the data (pixels that
// differ between `without_data` and `image`) is least covered.
void DrawLegend(cv::Mat& image, const cv::Mat& without_data, const PlotLayout& layout,
                const std::vector<PlotSeries>& series, const std::vector<PlotBand>& bands) {
  std::vector<std::string> labels;
  for (const PlotSeries& s : series) {
    if (!s.label.empty()) labels.push_back(s.label);
  }
  for (const PlotBand& b : bands) {
    if (!b.label.empty()) labels.push_back(b.label);
  }
  if (labels.empty()) return;
  int label_px = 0;
  for (const std::string& label : labels) label_px = std::max(label_px, plot::MeasureText(label).width);
  const cv::Size size(8 + 30 + label_px + 8, 6 + 18 * static_cast<int>(labels.size()));
  const int x_right = layout.right - 8 - size.width, y_bottom = layout.bottom - 8 - size.height;
  const std::array<cv::Point, 4> corners = {cv::Point(x_right, layout.top + 8), cv::Point(layout.left + 8, layout.top + 8),
                                            cv::Point(x_right, y_bottom), cv::Point(layout.left + 8, y_bottom)};
  cv::Mat changed;
  cv::absdiff(image, without_data, changed);
  cv::cvtColor(changed, changed, cv::COLOR_BGR2GRAY);
  const cv::Rect whole(0, 0, image.cols, image.rows);
  cv::Rect box;
  int least = -1;
  for (const cv::Point& corner : corners) {
    const cv::Rect candidate = cv::Rect(corner, size) & whole;
    const int covered = candidate.empty() ? 0 : cv::countNonZero(changed(candidate));
    if (least < 0 || covered < least) least = covered, box = cv::Rect(corner, size);
  }
  cv::rectangle(image, box, kWhite, cv::FILLED);
  cv::rectangle(image, box, cv::Scalar(200, 200, 200), 1);
  int row = 0;
  for (const PlotSeries& s : series) {
    if (s.label.empty()) continue;
    const cv::Point at(box.x + 8, box.y + 3 + 18 * row++ + 9);
    if (s.style == PlotSeries::Style::kMarkers) {
      legend::Text(image, s.label, at + cv::Point(30, 4), kText);
    } else {
      legend::LineSample(image, at, Bgr(s.rgb), s.thickness, s.label, kText);
    }
    if (s.style != PlotSeries::Style::kLine) {
      cv::circle(image, at + cv::Point(12, 0), s.thickness + 1, Bgr(s.rgb), cv::FILLED, cv::LINE_AA);
    }
  }
  for (const PlotBand& b : bands) {
    if (b.label.empty()) continue;
    const cv::Point at(box.x + 8, box.y + 3 + 18 * row++ + 9);
    legend::Swatch(image, at.x + 12, at.y - 7, cv::Vec3b(b.rgb[2], b.rgb[1], b.rgb[0]), b.label);
  }
}

cv::Mat DrawPlot(const std::vector<PlotSeries>& series, const PlotOptions& options) {
  const PlotLayout layout = ComputePlotLayout(series, options);
  cv::Mat image(options.height, options.width, CV_8UC3, kWhite);
  for (const PlotBand& band : options.bands) {
    const double from = std::max(layout.ToPixelX(band.x_from), static_cast<double>(layout.left));
    const double to = std::min(layout.ToPixelX(band.x_to), static_cast<double>(layout.right));
    if (from > to) continue;
    cv::rectangle(image, cv::Point(Round(from), layout.top), cv::Point(Round(to), layout.bottom), Bgr(band.rgb),
                  cv::FILLED);
  }
  for (double t : layout.x_ticks) {
    const int column = Round(layout.ToPixelX(t));
    cv::line(image, cv::Point(column, layout.top), cv::Point(column, layout.bottom), kGrid, 1);
  }
  for (double t : layout.y_ticks) {
    const int row = Round(layout.ToPixelY(t));
    cv::line(image, cv::Point(layout.left, row), cv::Point(layout.right, row), kGrid, 1);
  }
  const cv::Mat without_data = image.clone();
  cv::Mat frame = image(cv::Rect(cv::Point(layout.left, layout.top), cv::Point(layout.right + 1, layout.bottom + 1)));
  for (const PlotSeries& s : series) DrawSeries(frame, layout, s);
  DrawAxes(image, layout);
  const int centre_x = (layout.left + layout.right) / 2;
  if (!options.title.empty()) CentredText(image, options.title, centre_x, 22);
  if (!options.x_label.empty()) CentredText(image, options.x_label, centre_x, options.height - 10);
  if (!options.y_label.empty()) VerticalText(image, options.y_label, 6, (layout.top + layout.bottom) / 2);
  DrawLegend(image, without_data, layout, series, options.bands);
  return image;
}

std::string Describe(const PlotOptions& options) {
  return options.title.empty() ? std::string("the plot") : "the plot \"" + options.title + "\"";
}

}  // namespace

std::vector<uint8_t> RenderPlotPng(const std::vector<PlotSeries>& series, const PlotOptions& options) {
  return EncodeImage(DrawPlot(series, options), ".png", Describe(options));
}

void WritePlotPng(const std::string& path, const std::vector<PlotSeries>& series, const PlotOptions& options) {
  WriteFileAtomically(path, RenderPlotPng(series, options));
}

std::vector<uint8_t> RenderPlotGridPng(const std::vector<PlotPanel>& panels, int columns) {
  if (panels.empty()) throw std::invalid_argument("plot grid: no panel");
  if (columns < 1) throw std::invalid_argument("plot grid: columns = " + std::to_string(columns) + ": must be >= 1");
  std::vector<cv::Mat> images;
  cv::Size cell(0, 0);
  for (size_t i = 0; i < panels.size(); ++i) {
    try {
      images.push_back(DrawPlot(panels[i].series, panels[i].options));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("panel " + std::to_string(i) + ": " + e.what());
    }
    cell.width = std::max(cell.width, images.back().cols);
    cell.height = std::max(cell.height, images.back().rows);
  }
  const int used_columns = std::min(columns, static_cast<int>(panels.size()));
  const int rows = (static_cast<int>(panels.size()) + used_columns - 1) / used_columns;
  cv::Mat grid(rows * cell.height, used_columns * cell.width, CV_8UC3, kWhite);
  for (size_t i = 0; i < images.size(); ++i) {
    const int column = static_cast<int>(i) % used_columns, row = static_cast<int>(i) / used_columns;
    images[i].copyTo(grid(cv::Rect(column * cell.width, row * cell.height, images[i].cols, images[i].rows)));
  }
  return EncodeImage(grid, ".png", "the plot grid");
}

void WritePlotGridPng(const std::string& path, const std::vector<PlotPanel>& panels, int columns) {
  WriteFileAtomically(path, RenderPlotGridPng(panels, columns));
}

}  // namespace evermap::exporting
