// The predicted place map as PNG images (see temporal_export.h), drawn with
// OpenCV: one pixel per x-y cell column, scaled up, legend band below.
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

#include "evermap/core/atomic_file.h"
#include "evermap/core/error.h"
#include "evermap/export/image_file.h"
#include "evermap/export/temporal_export.h"
#include "legend.h"

namespace evermap::exporting {
namespace {

// The x-y key range of the cells (y flipped: north up) and the upscale factor.
struct Grid {
  temporal::CellKey min{65535, 65535, 65535}, max{0, 0, 0};
  int w = 0, h = 0, scale = 1;
  int Row(const temporal::CellKey& k) const { return max.y - k.y; }
  int Col(const temporal::CellKey& k) const { return k.x - min.x; }
};

Grid Bounds(const temporal::PlaceMap& place) {
  Grid g;
  place.ForEachCell([&](const temporal::CellView& cell) {
    g.min = {std::min(g.min.x, cell.key.x), std::min(g.min.y, cell.key.y), std::min(g.min.z, cell.key.z)};
    g.max = {std::max(g.max.x, cell.key.x), std::max(g.max.y, cell.key.y), std::max(g.max.z, cell.key.z)};
  });
  if (place.cell_count() == 0) g.min = g.max = temporal::CellKey{0, 0, 0};
  g.w = g.max.x - g.min.x + 1;
  g.h = g.max.y - g.min.y + 1;
  g.scale = std::max(1, (400 + std::max(g.w, g.h) - 1) / std::max(g.w, g.h));
  return g;
}

cv::Mat Upscale(const cv::Mat& img, int scale) {
  cv::Mat out(img.rows * scale, img.cols * scale, img.type());
  for (int y = 0; y < out.rows; ++y) {
    for (int x = 0; x < out.cols; ++x) out.at<cv::Vec3b>(y, x) = img.at<cv::Vec3b>(y / scale, x / scale);
  }
  return out;
}

const cv::Vec3b kSliceUnknownBgr(160, 90, 60);  // blue-grey

// The dynamics colour scale: hue by log period from 2 h (red) to one week
// (blue), brightness by the component's amplitude.
constexpr double kShortestPeriodS = 7200.0;
constexpr double kLongestPeriodS = 604800.0;
const cv::Vec3b kUnknownBgr(0, 0, 0);
const cv::Vec3b kStaticBgr(90, 90, 90);

cv::Vec3b PeriodColour(double period_s, double amplitude) {
  const double lo = std::log(kShortestPeriodS), hi = std::log(kLongestPeriodS);
  const double f = std::clamp((std::log(period_s) - lo) / (hi - lo), 0.0, 1.0);
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(f * 120.0, 255, std::clamp(80.0 + 350.0 * amplitude, 80.0, 255.0)));
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  return bgr.at<cv::Vec3b>(0, 0);
}

}  // namespace

std::vector<uint8_t> RenderSlicePng(const temporal::PlaceMap& place, std::span<const float> p, double z_m) {
  if (p.size() != place.cell_count()) throw UsageError("RenderSlicePng: prediction size mismatch");
  const Grid g = Bounds(place);
  cv::Mat img(g.h, g.w, CV_8UC3, cv::Scalar(kSliceUnknownBgr[0], kSliceUnknownBgr[1], kSliceUnknownBgr[2]));
  const uint16_t kz = place.AxisKey(z_m);
  place.ForEachCell([&](const temporal::CellView& cell) {
    if (cell.key.z != kz || cell.index >= p.size()) return;
    const auto v = static_cast<uint8_t>(std::lround(255.0 * (1.0 - p[cell.index])));
    img.at<cv::Vec3b>(g.Row(cell.key), g.Col(cell.key)) = cv::Vec3b(v, v, v);
  });
  const cv::Mat out = legend::WithBand(Upscale(img, g.scale), 24, [](cv::Mat& image, int y) {
    int x = legend::Swatch(image, 6, y + 5, cv::Vec3b(0, 0, 0), "occupied (p = 1)");
    x = legend::Swatch(image, x, y + 5, cv::Vec3b(255, 255, 255), "free (p = 0)");
    legend::Swatch(image, x, y + 5, kSliceUnknownBgr, "not in the map");
  });
  return EncodeImage(out, ".png", "the PNG slice");
}

void WriteSlicePng(const temporal::PlaceMap& place, std::span<const float> p, double z_m, const std::string& path) {
  WriteFileAtomically(path, RenderSlicePng(place, p, z_m));
}

std::vector<uint8_t> RenderDynamicsPng(const temporal::PlaceMap& place) {
  const Grid g = Bounds(place);
  cv::Mat img(g.h, g.w, CV_8UC3, cv::Scalar(kUnknownBgr[0], kUnknownBgr[1], kUnknownBgr[2]));
  cv::Mat best_amp(g.h, g.w, CV_32F, cv::Scalar(-1.0f));
  const spectral::SpectralArray& cells = place.cells();
  place.ForEachCell([&](const temporal::CellView& cell) {
    if (cell.index >= cells.size()) return;
    const int row = g.Row(cell.key), col = g.Col(cell.key);
    const auto comps = cells.ComponentsOf(cell.index);
    const float amp = comps.empty() ? 0.0f : static_cast<float>(std::hypot(comps[0].re, comps[0].im));
    if (amp <= best_amp.at<float>(row, col)) return;
    best_amp.at<float>(row, col) = amp;
    img.at<cv::Vec3b>(row, col) =
        comps.empty() ? kStaticBgr : PeriodColour(cells.candidates().periods_s()[comps[0].candidate], amp);
  });
  // Legend: the period scale (brightest amplitude), then static and unknown.
  const cv::Mat out = legend::WithBand(Upscale(img, g.scale), 44, [](cv::Mat& image, int y) {
    int x = 6;
    for (const auto& [period, name] : {std::pair{7200.0, "2 h"}, std::pair{21600.0, "6 h"},
                                       std::pair{86400.0, "1 day"}, std::pair{302400.0, "3.5 days"},
                                       std::pair{604800.0, "1 week"}}) {
      x = legend::Swatch(image, x, y + 5, PeriodColour(period, 1.0), name);
    }
    x = legend::Swatch(image, 6, y + 25, kStaticBgr, "static");
    legend::Swatch(image, x, y + 25, kUnknownBgr, "not in the map   (per x, y column: its strongest cell)");
  });
  return EncodeImage(out, ".png", "the dynamics PNG");
}

void WriteDynamicsPng(const temporal::PlaceMap& place, const std::string& path) {
  WriteFileAtomically(path, RenderDynamicsPng(place));
}

}  // namespace evermap::exporting
