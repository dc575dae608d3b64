#include "evermap/temporal/exports.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "evermap/core/atomic_file.h"
#include "evermap/core/error.h"

namespace evermap::temporal {

CellCounts CountCells(std::span<const float> p, double threshold) {
  CellCounts c;
  for (float v : p) (v >= threshold ? c.occupied : c.free)++;
  return c;
}

std::vector<uint8_t> EncodeOctomapBt(const PlaceMap& place, std::span<const float> p) {
  if (p.size() != place.cell_count()) throw UsageError("EncodeOctomapBt: prediction size mismatch");
  octomap::OcTree tree(place.tree().getResolution());
  for (auto it = place.tree().begin_leafs(), end = place.tree().end_leafs(); it != end; ++it) {
    const uint32_t c = it->cell();
    if (c >= p.size()) continue;
    const double q = std::clamp(static_cast<double>(p[c]), 0.001, 0.999);
    tree.setNodeValue(it.getKey(), static_cast<float>(std::log(q / (1 - q))));
  }
  std::ostringstream out(std::ios::binary);
  if (!tree.writeBinary(out)) throw IoError("octomap: writing the binary tree failed");
  const std::string s = out.str();
  return {s.begin(), s.end()};
}

CellCounts WriteOctomapBt(const PlaceMap& place, std::span<const float> p, const std::string& path) {
  WriteFileAtomically(path, EncodeOctomapBt(place, p));
  return CountCells(p);
}

namespace {

struct Grid {
  octomap::OcTreeKey min{65535, 65535, 65535}, max{0, 0, 0};
  int w = 0, h = 0, scale = 1;
};

Grid Bounds(const PlaceMap& place) {
  Grid g;
  for (auto it = place.tree().begin_leafs(), end = place.tree().end_leafs(); it != end; ++it) {
    const octomap::OcTreeKey k = it.getKey();
    for (int a = 0; a < 3; ++a) {
      g.min[a] = std::min(g.min[a], k[a]);
      g.max[a] = std::max(g.max[a], k[a]);
    }
  }
  if (place.cell_count() == 0) g.min = g.max = octomap::OcTreeKey(0, 0, 0);
  g.w = g.max[0] - g.min[0] + 1;
  g.h = g.max[1] - g.min[1] + 1;
  g.scale = std::max(1, (400 + std::max(g.w, g.h) - 1) / std::max(g.w, g.h));
  return g;
}

void WritePng(const cv::Mat& image, const std::string& path) {
  std::vector<uint8_t> bytes;
  if (!cv::imencode(".png", image, bytes)) throw IoError(path + ": PNG encoding failed");
  WriteFileAtomically(path, bytes);
}

cv::Mat Upscale(const cv::Mat& img, int scale) {
  cv::Mat out(img.rows * scale, img.cols * scale, img.type());
  for (int y = 0; y < out.rows; ++y) {
    for (int x = 0; x < out.cols; ++x) out.at<cv::Vec3b>(y, x) = img.at<cv::Vec3b>(y / scale, x / scale);
  }
  return out;
}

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

// One legend entry: a swatch and its label, left to right from `x`.
int Swatch(cv::Mat& img, int x, int y, const cv::Vec3b& colour, const std::string& label) {
  cv::rectangle(img, cv::Rect(x, y, 14, 14), cv::Scalar(colour[0], colour[1], colour[2]), cv::FILLED);
  cv::rectangle(img, cv::Rect(x, y, 14, 14), cv::Scalar(200, 200, 200), 1);
  cv::putText(img, label, cv::Point(x + 18, y + 12), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(20, 20, 20), 1,
              cv::LINE_AA);
  int baseline = 0;
  return x + 18 + cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 0.4, 1, &baseline).width + 12;
}

// `map` with a white legend band below it.
cv::Mat WithLegend(const cv::Mat& map, int rows, const std::function<void(cv::Mat&, int)>& draw) {
  const int width = std::max(map.cols, 420);
  cv::Mat out(map.rows + rows, width, CV_8UC3, cv::Scalar(255, 255, 255));
  map.copyTo(out(cv::Rect(0, 0, map.cols, map.rows)));
  draw(out, map.rows);
  return out;
}

}  // namespace

void WritePngSlice(const PlaceMap& place, std::span<const float> p, double z_m, const std::string& path) {
  if (p.size() != place.cell_count()) throw UsageError("WritePngSlice: prediction size mismatch");
  const Grid g = Bounds(place);
  cv::Mat img(g.h, g.w, CV_8UC3, cv::Scalar(160, 90, 60));  // unknown: blue-grey (BGR)
  const octomap::key_type kz = place.tree().coordToKey(z_m);
  for (auto it = place.tree().begin_leafs(), end = place.tree().end_leafs(); it != end; ++it) {
    const octomap::OcTreeKey k = it.getKey();
    if (k[2] != kz || it->cell() >= p.size()) continue;
    const auto v = static_cast<uint8_t>(std::lround(255.0 * (1.0 - p[it->cell()])));
    img.at<cv::Vec3b>(g.max[1] - k[1], k[0] - g.min[0]) = cv::Vec3b(v, v, v);  // north up
  }
  WritePng(WithLegend(Upscale(img, g.scale), 24,
                      [](cv::Mat& out, int y) {
                        int x = Swatch(out, 6, y + 5, cv::Vec3b(0, 0, 0), "occupied (p = 1)");
                        x = Swatch(out, x, y + 5, cv::Vec3b(255, 255, 255), "free (p = 0)");
                        Swatch(out, x, y + 5, cv::Vec3b(160, 90, 60), "not in the map");
                      }),
           path);
}

void WriteDynamicsPng(const PlaceMap& place, const std::string& path) {
  const Grid g = Bounds(place);
  cv::Mat img(g.h, g.w, CV_8UC3, cv::Scalar(kUnknownBgr[0], kUnknownBgr[1], kUnknownBgr[2]));
  cv::Mat best_amp(g.h, g.w, CV_32F, cv::Scalar(-1.0f));
  const spectral::SpectralArray& cells = place.cells();
  for (auto it = place.tree().begin_leafs(), end = place.tree().end_leafs(); it != end; ++it) {
    const octomap::OcTreeKey k = it.getKey();
    const uint32_t c = it->cell();
    if (c >= cells.size()) continue;
    const int row = g.max[1] - k[1], col = k[0] - g.min[0];
    const auto comps = cells.ComponentsOf(c);
    const float amp = comps.empty() ? 0.0f : static_cast<float>(std::hypot(comps[0].re, comps[0].im));
    if (amp <= best_amp.at<float>(row, col)) continue;
    best_amp.at<float>(row, col) = amp;
    if (comps.empty()) {
      img.at<cv::Vec3b>(row, col) = kStaticBgr;
      continue;
    }
    img.at<cv::Vec3b>(row, col) = PeriodColour(cells.candidates().periods_s()[comps[0].candidate], amp);
  }
  // Legend: the period scale (brightest amplitude), then static and unknown.
  WritePng(WithLegend(Upscale(img, g.scale), 44,
                      [](cv::Mat& out, int y) {
                        int x = 6;
                        for (const auto& [period, name] : {std::pair{7200.0, "2 h"}, std::pair{21600.0, "6 h"},
                                                           std::pair{86400.0, "1 day"},
                                                           std::pair{302400.0, "3.5 days"},
                                                           std::pair{604800.0, "1 week"}}) {
                          x = Swatch(out, x, y + 5, PeriodColour(period, 1.0), name);
                        }
                        x = Swatch(out, 6, y + 25, kStaticBgr, "static");
                        x = Swatch(out, x, y + 25, kUnknownBgr, "not in the map   (per x, y column: its strongest cell)");
                      }),
           path);
}

MemoryReport Measure(const PlaceMap& place) {
  MemoryReport m;
  m.cells = place.cell_count();
  m.dynamic_cells = place.cells().dynamic_count();
  m.static_cells = m.cells - m.dynamic_cells;
  m.octree_bytes = place.OctreeBytes();
  m.fixed_bytes = place.cells().FixedBytes();
  m.spectral_bytes = place.SpectralBytes() - m.fixed_bytes;
  if (m.cells > 0) {
    m.node_bytes_per_cell = static_cast<double>(m.octree_bytes) / static_cast<double>(m.cells);
    m.spectral_bytes_per_cell = static_cast<double>(m.spectral_bytes) / static_cast<double>(m.cells);
  }
  m.raw_bits = place.stats().samples;
  const uint64_t total = m.spectral_bytes + m.fixed_bytes;
  if (total > 0) m.compression_ratio = static_cast<double>(m.raw_bits) / 8.0 / static_cast<double>(total);
  return m;
}

}  // namespace evermap::temporal
