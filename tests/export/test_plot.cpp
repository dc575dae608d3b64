// Plots (plot.h) checked against where the data must land: the PNG is
// decoded and the pixels at the rows / columns PlotLayout maps known values
// to are compared with the series' colour. Also the nice ticks, the
// contract's errors, determinism and the small-multiples size.
#include "evermap/export/plot.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "test_files.h"

namespace evermap::exporting {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const std::array<uint8_t, 3> kRed = {220, 30, 30};

cv::Mat Decode(const std::vector<uint8_t>& png) {
  cv::Mat image = cv::imdecode(png, cv::IMREAD_COLOR);
  EXPECT_FALSE(image.empty());
  return image;
}

int Round(double v) { return static_cast<int>(std::lround(v)); }

// Largest channel difference between the pixel and an RGB colour.
int Distance(const cv::Mat& image, int column, int row, const std::array<uint8_t, 3>& rgb) {
  const cv::Vec3b p = image.at<cv::Vec3b>(row, column);
  return std::max({std::abs(p[2] - rgb[0]), std::abs(p[1] - rgb[1]), std::abs(p[0] - rgb[2])});
}
bool Near(const cv::Mat& image, int column, int row, const std::array<uint8_t, 3>& rgb) {
  return Distance(image, column, row, rgb) <= 40;
}
// A pixel with the red series' hue (red high, green and blue low), even blended.
bool Reddish(const cv::Mat& image, int column, int row) {
  const cv::Vec3b p = image.at<cv::Vec3b>(row, column);
  return p[2] > p[1] + 40 && p[2] > p[0] + 40;
}

PlotSeries Horizontal(double y, std::array<uint8_t, 3> rgb = kRed) {
  PlotSeries s;
  s.rgb = rgb;
  s.style = PlotSeries::Style::kLine;
  for (int i = 0; i <= 10; ++i) {
    s.x.push_back(i);
    s.y.push_back(y);
  }
  return s;
}

PlotOptions TenByTen() {
  PlotOptions options;
  options.title = "test";
  options.x_label = "x";
  options.y_label = "y";
  options.x_min = 0.0, options.x_max = 10.0, options.y_min = 0.0, options.y_max = 10.0;
  return options;
}

TEST(PlotTicks, NiceTicksUseOneTwoFiveSteps) {
  EXPECT_EQ(NiceTicks(0.0, 1.0, 8), (std::vector<double>{0.0, 0.2, 0.4, 0.6, 0.8, 1.0}));
  EXPECT_EQ(NiceTicks(3.0, 147.0, 8), (std::vector<double>{0.0, 50.0, 100.0, 150.0}));
  EXPECT_EQ(NiceTicks(-0.3, 0.7, 8), (std::vector<double>{-0.4, -0.2, 0.0, 0.2, 0.4, 0.6, 0.8}));
  EXPECT_EQ(NiceTicks(0.0, 10.0, 11), (std::vector<double>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
  EXPECT_EQ(NiceTicks(1990.0, 2030.0, 5), (std::vector<double>{1990, 2000, 2010, 2020, 2030}));
  EXPECT_EQ(NiceTicks(1990.0, 2030.0, 4), (std::vector<double>{1980, 2000, 2020, 2040}));
  EXPECT_EQ(NiceTicks(-1.0, 1.0, 3), (std::vector<double>{-1.0, 0.0, 1.0}));
  for (int max_ticks = 3; max_ticks <= 12; ++max_ticks) {
    const std::vector<double> ticks = NiceTicks(0.013, 0.0871, max_ticks);
    ASSERT_LE(static_cast<int>(ticks.size()), max_ticks);
    EXPECT_LE(ticks.front(), 0.013);
    EXPECT_GE(ticks.back(), 0.0871);
  }
  EXPECT_THROW(NiceTicks(1.0, 1.0, 8), std::invalid_argument);
  EXPECT_THROW(NiceTicks(2.0, 1.0, 8), std::invalid_argument);
  EXPECT_THROW(NiceTicks(kNaN, 1.0, 8), std::invalid_argument);
  EXPECT_THROW(NiceTicks(0.0, std::numeric_limits<double>::infinity(), 8), std::invalid_argument);
  EXPECT_THROW(NiceTicks(-1.0, 1.0, 2), std::invalid_argument);
}

TEST(PlotLayout, DefaultRangesAddMarginsAndIncludeZero) {
  PlotSeries s;
  s.x = {0.0, 10.0, kNaN, 1e9};
  s.y = {2.0, 12.0, 100.0, kNaN};  // the last two points are gaps and do not count
  PlotOptions options;
  PlotLayout layout = ComputePlotLayout({s}, options);
  EXPECT_DOUBLE_EQ(layout.x_min, -0.5);
  EXPECT_DOUBLE_EQ(layout.x_max, 10.5);
  EXPECT_DOUBLE_EQ(layout.y_min, 0.0);
  EXPECT_DOUBLE_EQ(layout.y_max, 12.6);
  options.include_zero = false;
  layout = ComputePlotLayout({s}, options);
  EXPECT_DOUBLE_EQ(layout.y_min, 1.5);
  EXPECT_DOUBLE_EQ(layout.y_max, 12.5);
  s.y_error = {1.0, 0.5, 0.0, 0.0};  // error bars widen y: [1, 12.5]
  layout = ComputePlotLayout({s}, options);
  EXPECT_DOUBLE_EQ(layout.y_min, 1.0 - 0.05 * 11.5);
  EXPECT_DOUBLE_EQ(layout.y_max, 12.5 + 0.05 * 11.5);

  const PlotLayout empty = ComputePlotLayout({}, PlotOptions{});
  EXPECT_DOUBLE_EQ(empty.x_min, 0.0);
  EXPECT_DOUBLE_EQ(empty.x_max, 1.0);
  EXPECT_EQ(empty.x_ticks, NiceTicks(0.0, 1.0, 8));
  EXPECT_EQ(empty.y_ticks, NiceTicks(0.0, 1.0, 8));

  const PlotLayout ten = ComputePlotLayout({}, TenByTen());
  EXPECT_EQ(ten.y_ticks, (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_DOUBLE_EQ(ten.ToPixelX(0.0), ten.left);
  EXPECT_DOUBLE_EQ(ten.ToPixelX(10.0), ten.right);
  EXPECT_DOUBLE_EQ(ten.ToPixelY(0.0), ten.bottom);
  EXPECT_DOUBLE_EQ(ten.ToPixelY(10.0), ten.top);
  EXPECT_GT(ten.left, 20);
  EXPECT_LT(ten.right, 900 - 10);
}

TEST(PlotRender, HorizontalSeriesLandsHalfwayUpTheFrame) {
  const PlotOptions options = TenByTen();
  const PlotLayout layout = ComputePlotLayout({Horizontal(5.0)}, options);
  const cv::Mat image = Decode(RenderPlotPng({Horizontal(5.0)}, options));
  ASSERT_EQ(image.cols, options.width);
  ASSERT_EQ(image.rows, options.height);
  EXPECT_DOUBLE_EQ(layout.ToPixelY(5.0), 0.5 * (layout.top + layout.bottom));
  const int row = Round(layout.ToPixelY(5.0));
  for (int column = layout.left + 2; column <= layout.right - 2; column += 7) {
    EXPECT_TRUE(Near(image, column, row, kRed)) << "column " << column << " row " << row;
  }
  // Nowhere else in the frame is red.
  for (int r = layout.top + 1; r < layout.bottom; ++r) {
    if (std::abs(r - row) <= 2) continue;
    for (int column = layout.left + 1; column < layout.right; ++column) {
      ASSERT_FALSE(Reddish(image, column, r)) << "column " << column << " row " << r;
    }
  }
  // The frame's four sides are drawn (not white) and the background outside is white.
  const cv::Vec3b white(255, 255, 255);
  EXPECT_NE(image.at<cv::Vec3b>(layout.top, (layout.left + layout.right) / 2), white);
  EXPECT_NE(image.at<cv::Vec3b>(layout.bottom, (layout.left + layout.right) / 2 + 3), white);
  EXPECT_NE(image.at<cv::Vec3b>(layout.top + 3, layout.left), white);
  EXPECT_NE(image.at<cv::Vec3b>(layout.top + 3, layout.right), white);
  EXPECT_EQ(image.at<cv::Vec3b>(1, 1), white);

  // y grows upwards: 7.5 lands a quarter of the frame below its top.
  const cv::Mat upper = Decode(RenderPlotPng({Horizontal(7.5)}, options));
  const int quarter = Round(layout.top + 0.25 * (layout.bottom - layout.top));
  EXPECT_TRUE(Near(upper, (layout.left + layout.right) / 2, quarter, kRed));
  EXPECT_FALSE(Reddish(upper, (layout.left + layout.right) / 2, Round(layout.top + 0.75 * (layout.bottom - layout.top))));
}

TEST(PlotRender, ErrorBarsReachTheirRowsWithCaps) {
  PlotSeries s;
  s.rgb = kRed;
  s.style = PlotSeries::Style::kMarkers;
  s.thickness = 1;
  s.x = {5.0};
  s.y = {5.0};
  s.y_error = {2.5};
  const PlotOptions options = TenByTen();
  const PlotLayout layout = ComputePlotLayout({s}, options);
  const cv::Mat image = Decode(RenderPlotPng({s}, options));
  const int column = Round(layout.ToPixelX(5.0));
  const int top = Round(layout.ToPixelY(7.5)), bottom = Round(layout.ToPixelY(2.5));
  for (int row = top; row <= bottom; ++row) EXPECT_TRUE(Near(image, column, row, kRed)) << "row " << row;
  for (int dx : {-4, -3, 3, 4}) {  // the caps, beyond the marker's radius of 2
    EXPECT_TRUE(Near(image, column + dx, top, kRed)) << "cap at the top, dx " << dx;
    EXPECT_TRUE(Near(image, column + dx, bottom, kRed)) << "cap at the bottom, dx " << dx;
    EXPECT_FALSE(Reddish(image, column + dx, (top + bottom) / 2 - 6)) << "no cap between the ends, dx " << dx;
  }
  for (int row : {top - 2, top - 5, bottom + 2, bottom + 5}) {
    EXPECT_FALSE(Reddish(image, column, row)) << "the bar stops at its ends: row " << row;
  }
  // The marker: a filled circle at (5, 5).
  EXPECT_TRUE(Near(image, column + 1, Round(layout.ToPixelY(5.0)) + 1, kRed));

  s.y_error = {kNaN};  // no bar, the marker only
  const cv::Mat bare = Decode(RenderPlotPng({s}, options));
  EXPECT_FALSE(Reddish(bare, column, top));
  EXPECT_TRUE(Reddish(bare, column, Round(layout.ToPixelY(5.0))));
}

TEST(PlotRender, NonFinitePointBreaksTheLine) {
  PlotSeries s = Horizontal(5.0);
  s.y[5] = kNaN;
  s.x[8] = std::numeric_limits<double>::infinity();
  const PlotOptions options = TenByTen();
  const PlotLayout layout = ComputePlotLayout({s}, options);
  const cv::Mat image = Decode(RenderPlotPng({s}, options));
  const int row = Round(layout.ToPixelY(5.0));
  auto red_between = [&](double from, double to) {
    int red = 0;
    for (int c = Round(layout.ToPixelX(from)) + 3; c <= Round(layout.ToPixelX(to)) - 3; ++c) {
      for (int r = row - 2; r <= row + 2; ++r) red += Reddish(image, c, r);
    }
    return red;
  };
  EXPECT_GT(red_between(1.0, 4.0), 0);
  EXPECT_EQ(red_between(4.0, 6.0), 0) << "y[5] is NaN";
  EXPECT_GT(red_between(6.0, 7.0), 0);
  EXPECT_EQ(red_between(7.0, 9.0), 0) << "x[8] is infinite";
  EXPECT_GT(red_between(9.0, 10.0), 0);
}

TEST(PlotRender, BandsFillTheirSpanBehindTheData) {
  PlotOptions options = TenByTen();
  PlotBand band;
  band.x_from = 2.5;
  band.x_to = 4.5;
  band.rgb = {200, 230, 255};
  options.bands = {band};
  const PlotSeries s = Horizontal(5.0);
  const PlotLayout layout = ComputePlotLayout({s}, options);
  const cv::Mat image = Decode(RenderPlotPng({s}, options));
  const int row = Round(layout.ToPixelY(3.0));  // between the grid rows of 2 and 4
  const int from = Round(layout.ToPixelX(2.5)), to = Round(layout.ToPixelX(4.5));
  const int grid_column = Round(layout.ToPixelX(4.0));
  for (int column = from; column <= to; ++column) {
    if (column == grid_column) continue;
    ASSERT_EQ(Distance(image, column, row, band.rgb), 0) << "column " << column;
  }
  EXPECT_EQ(Distance(image, from - 2, row, {255, 255, 255}), 0);
  EXPECT_EQ(Distance(image, to + 2, row, {255, 255, 255}), 0);
  // The data is drawn over the band.
  EXPECT_TRUE(Near(image, Round(layout.ToPixelX(3.0)), Round(layout.ToPixelY(5.0)), kRed));
}

TEST(PlotRender, LegendGoesWhereItHidesLeastData) {
  const std::array<uint8_t, 3> border = {200, 200, 200};
  PlotSeries low = Horizontal(1.0);
  low.label = "low";
  const PlotOptions options = TenByTen();
  const PlotLayout layout = ComputePlotLayout({low}, options);
  cv::Mat image = Decode(RenderPlotPng({low}, options));
  // Data at the bottom: the legend box's top-right corner is 8 px inside the frame's.
  EXPECT_EQ(Distance(image, layout.right - 9, layout.top + 8, border), 0);
  EXPECT_NE(Distance(image, layout.left + 8, layout.top + 8, border), 0);

  PlotSeries high;
  high.label = "high";
  high.rgb = kRed;
  for (int i = 5; i <= 10; ++i) high.x.push_back(i), high.y.push_back(9.5);  // top right only
  image = Decode(RenderPlotPng({low, high}, options));
  EXPECT_EQ(Distance(image, layout.left + 8, layout.top + 8, border), 0) << "moved to the top left";
  EXPECT_NE(Distance(image, layout.right - 9, layout.top + 8, border), 0);
}

TEST(PlotRender, FarAwayDataIsClippedToTheFrame) {
  PlotSeries s;
  s.rgb = kRed;
  s.x = {0.0, 5.0, 10.0, 1e300};
  s.y = {-1e300, 5.0, 1e300, 5.0};
  s.y_error = {1e300, 1e300, 0.0, 1.0};
  const PlotOptions options = TenByTen();
  const PlotLayout layout = ComputePlotLayout({s}, options);
  const cv::Mat image = Decode(RenderPlotPng({s}, options));
  const int column = Round(layout.ToPixelX(5.0));
  EXPECT_TRUE(Near(image, column, Round(layout.ToPixelY(5.0)), kRed));
  EXPECT_TRUE(Near(image, column, layout.top + 3, kRed)) << "the bar runs to the frame";
  for (int c = 0; c < image.cols; ++c) {
    for (int r : {layout.top - 3, layout.bottom + 3}) ASSERT_FALSE(Reddish(image, c, r)) << c << ", " << r;
  }
  for (int r = 0; r < image.rows; ++r) ASSERT_FALSE(Reddish(image, layout.right + 3, r)) << r;

  PlotSeries wide;
  wide.x = {0.0, 1.0};
  wide.y = {-1.5e308, 1.5e308};  // the span overflows
  EXPECT_THROW(RenderPlotPng({wide}, PlotOptions{}), std::invalid_argument);
}

TEST(PlotRender, ContractViolationsThrowNamingTheCulprit) {
  PlotSeries ok = Horizontal(1.0);
  PlotSeries bad = Horizontal(2.0);
  bad.label = "adaptive";
  bad.y.pop_back();
  auto message = [](const std::vector<PlotSeries>& series, const PlotOptions& options) -> std::string {
    try {
      RenderPlotPng(series, options);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no exception";
  };
  std::string what = message({ok, bad}, PlotOptions{});
  EXPECT_NE(what.find("series 1"), std::string::npos) << what;
  EXPECT_NE(what.find("adaptive"), std::string::npos) << what;
  EXPECT_NE(what.find("11"), std::string::npos) << what;

  bad = Horizontal(2.0);
  bad.y_error.assign(11, 0.5);
  bad.y_error[3] = -0.1;
  what = message({ok, bad}, PlotOptions{});
  EXPECT_NE(what.find("y_error[3]"), std::string::npos) << what;
  bad.y_error.pop_back();
  what = message({bad}, PlotOptions{});
  EXPECT_NE(what.find("y_error has 10"), std::string::npos) << what;
  bad = Horizontal(2.0);
  bad.thickness = 0;
  EXPECT_NE(message({bad}, PlotOptions{}).find("thickness"), std::string::npos);

  EXPECT_FALSE(PlotOptions{}.Validate().has_value());
  PlotOptions options;
  options.width = 100;
  EXPECT_NE(message({ok}, options).find("PlotOptions.width = 100"), std::string::npos);
  options = PlotOptions{};
  options.y_min = 3.0;
  options.y_max = 3.0;
  EXPECT_NE(message({ok}, options).find("y_min"), std::string::npos);
  options = PlotOptions{};
  options.x_max = kNaN;
  EXPECT_NE(message({ok}, options).find("x_max"), std::string::npos);
  options = PlotOptions{};
  options.bands = {PlotBand{5.0, 4.0, "", {1, 2, 3}}};
  EXPECT_NE(message({ok}, options).find("bands[0].x_from"), std::string::npos);
  options = PlotOptions{};
  options.x_min = 50.0;  // above all the data's x: the range from the data would be empty
  EXPECT_NE(message({ok}, options).find("x_min"), std::string::npos);
}

TEST(PlotRender, EmptyAndAllGapPlotsDrawAxesOnly) {
  PlotSeries gaps;
  gaps.label = "nothing";
  gaps.x = {kNaN, 1.0};
  gaps.y = {1.0, kNaN};
  for (const auto& series : {std::vector<PlotSeries>{}, std::vector<PlotSeries>{gaps}}) {
    const PlotOptions options;
    const cv::Mat image = Decode(RenderPlotPng(series, options));
    ASSERT_EQ(image.cols, options.width);
    ASSERT_EQ(image.rows, options.height);
    const PlotLayout layout = ComputePlotLayout(series, options);
    EXPECT_NE(image.at<cv::Vec3b>((layout.top + layout.bottom) / 2, layout.left), cv::Vec3b(255, 255, 255));
  }
}

TEST(PlotRender, SameInputGivesTheSameBytes) {
  PlotSeries a = Horizontal(3.0);
  a.label = "static";
  a.style = PlotSeries::Style::kLineAndMarkers;
  a.y_error.assign(a.x.size(), 0.7);
  PlotSeries b = Horizontal(6.5, {31, 119, 180});
  b.label = "adaptive";
  for (size_t i = 0; i < b.y.size(); ++i) b.y[i] += 0.3 * std::sin(static_cast<double>(i));
  PlotOptions options;
  options.title = "similarity per run";
  options.x_label = "run";
  options.y_label = "matched features";
  options.bands = {PlotBand{4.0, 6.0, "parcel on the path"}};
  const std::vector<uint8_t> first = RenderPlotPng({a, b}, options);
  EXPECT_EQ(first, RenderPlotPng({a, b}, options));
  const testing::TempDir dir;
  WritePlotPng((dir / "plot.png").string(), {a, b}, options);
  EXPECT_EQ(testing::ReadBytes(dir / "plot.png"), first);
  b.y[4] += 0.5;
  EXPECT_NE(RenderPlotPng({a, b}, options), first);
}

TEST(PlotGrid, PanelsTileInColumnsOfTheLargestCell) {
  std::vector<PlotPanel> panels;
  for (int i = 0; i < 5; ++i) {
    PlotPanel panel;
    panel.series = {Horizontal(i + 1.0)};
    panel.options.title = "node " + std::to_string(i + 1);
    panel.options.width = 300;
    panel.options.height = 200;
    panels.push_back(panel);
  }
  cv::Mat grid = Decode(RenderPlotGridPng(panels, 2));
  EXPECT_EQ(grid.cols, 2 * 300);
  EXPECT_EQ(grid.rows, 3 * 200);
  // Panel 3 (row 1, column 1) is the panel rendered alone, in place.
  const cv::Mat alone = Decode(RenderPlotPng(panels[3].series, panels[3].options));
  EXPECT_EQ(cv::norm(grid(cv::Rect(300, 200, 300, 200)), alone, cv::NORM_INF), 0.0);
  // Columns above the panel count shrink to the panels.
  grid = Decode(RenderPlotGridPng({panels[0], panels[1]}, 4));
  EXPECT_EQ(grid.cols, 600);
  EXPECT_EQ(grid.rows, 200);
  panels[1].options.width = 350;
  panels[1].options.height = 180;
  grid = Decode(RenderPlotGridPng(panels, 3));
  EXPECT_EQ(grid.cols, 3 * 350);
  EXPECT_EQ(grid.rows, 2 * 200);

  const testing::TempDir dir;
  WritePlotGridPng((dir / "grid.png").string(), panels, 3);
  EXPECT_EQ(testing::ReadBytes(dir / "grid.png"), RenderPlotGridPng(panels, 3));

  panels[2].series[0].y.pop_back();
  try {
    RenderPlotGridPng(panels, 2);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("panel 2: series 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(RenderPlotGridPng({}, 2), std::invalid_argument);
  EXPECT_THROW(RenderPlotGridPng({panels[0]}, 0), std::invalid_argument);
}

}  // namespace
}  // namespace evermap::exporting
