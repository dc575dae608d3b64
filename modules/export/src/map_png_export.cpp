// The map as a PNG top view (see map_export.h), drawn with OpenCV.
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "evermap/core/atomic_file.h"
#include "evermap/core/options.h"
#include "evermap/export/image_file.h"
#include "evermap/export/map_export.h"
#include "legend.h"

namespace evermap::exporting {
namespace {

const cv::Scalar kBackground(255, 255, 255);
const cv::Scalar kGrid(232, 232, 232);
const cv::Scalar kOdometry(130, 130, 130);  // BGR
const cv::Scalar kVisual(230, 110, 40);
const cv::Scalar kNode(40, 40, 210);
const cv::Scalar kText(30, 30, 30);

// Extra room right of the map for node labels and above it for the legend.
constexpr int kLabelRoomPx = 130;
constexpr int kLegendRoomPx = 20;

struct Frame {
  double min_x, max_y;  // world coordinates of the top-left corner of the margin box
  double scale;         // pixels per metre
  int margin;
  cv::Point2d operator()(double x, double y) const {
    return {margin + (x - min_x) * scale, margin + kLegendRoomPx + (max_y - y) * scale};
  }
};

void Bounds(const map::HybridMap& map, double& min_x, double& min_y, double& max_x, double& max_y) {
  min_x = min_y = std::numeric_limits<double>::infinity();
  max_x = max_y = -std::numeric_limits<double>::infinity();
  for (const auto& [id, p] : map.graph.poses) {
    min_x = std::min(min_x, p.x);
    max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y);
    max_y = std::max(max_y, p.y);
  }
  if (map.graph.poses.empty()) min_x = min_y = max_x = max_y = 0.0;
  // At least a 2 m square, so tiny maps still show a scale bar.
  const double cx = (min_x + max_x) / 2, cy = (min_y + max_y) / 2;
  const double hx = std::max(1.0, (max_x - min_x) / 2), hy = std::max(1.0, (max_y - min_y) / 2);
  min_x = cx - hx;
  max_x = cx + hx;
  min_y = cy - hy;
  max_y = cy + hy;
}

cv::Point Round(const cv::Point2d& p) { return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))}; }

}  // namespace

TopViewSize ComputeTopViewSize(const map::HybridMap& map, const TopViewOptions& options) {
  config::ThrowIfInvalid(options, "top view options");
  double min_x, min_y, max_x, max_y;
  Bounds(map, min_x, min_y, max_x, max_y);
  const double room_x = std::max(1, options.max_size_px - 2 * options.margin_px - kLabelRoomPx);
  const double room_y = std::max(1, options.max_size_px - 2 * options.margin_px - kLegendRoomPx);
  TopViewSize size;
  size.pixels_per_m = std::min({options.pixels_per_m, room_x / (max_x - min_x), room_y / (max_y - min_y)});
  size.width =
      2 * options.margin_px + kLabelRoomPx + static_cast<int>(std::ceil((max_x - min_x) * size.pixels_per_m));
  size.height =
      2 * options.margin_px + kLegendRoomPx + static_cast<int>(std::ceil((max_y - min_y) * size.pixels_per_m));
  return size;
}

std::vector<uint8_t> RenderTopViewPng(const map::HybridMap& map, const TopViewOptions& options) {
  const TopViewSize size = ComputeTopViewSize(map, options);
  double min_x, min_y, max_x, max_y;
  Bounds(map, min_x, min_y, max_x, max_y);
  const Frame px{min_x, max_y, size.pixels_per_m, options.margin_px};
  cv::Mat image(size.height, size.width, CV_8UC3, kBackground);

  // 1 m grid.
  for (double x = std::ceil(min_x); x <= max_x; x += 1.0) {
    cv::line(image, Round(px(x, min_y)), Round(px(x, max_y)), kGrid, 1);
  }
  for (double y = std::ceil(min_y); y <= max_y; y += 1.0) {
    cv::line(image, Round(px(min_x, y)), Round(px(max_x, y)), kGrid, 1);
  }
  // Edges: odometry solid grey, visual blue.
  for (const map::GraphEdge& e : map.graph.edges) {
    const evermap::Pose2D& a = map.graph.poses.at(e.from);
    const evermap::Pose2D& b = map.graph.poses.at(e.to);
    const bool visual = e.kind == map::EdgeKind::kVisual;
    cv::line(image, Round(px(a.x, a.y)), Round(px(b.x, b.y)), visual ? kVisual : kOdometry, visual ? 1 : 2,
             cv::LINE_AA);
  }
  // Nodes: a disc, a heading tick, "<id> L<ltm>/S<stm>".
  const int radius = std::max(3, static_cast<int>(std::lround(0.12 * size.pixels_per_m)));
  for (const auto& [id, node] : map.nodes) {
    const evermap::Pose2D& p = map.graph.poses.at(id);
    const cv::Point centre = Round(px(p.x, p.y));
    cv::circle(image, centre, radius, kNode, cv::FILLED, cv::LINE_AA);
    const double tick = 2.5 * radius / size.pixels_per_m;
    cv::line(image, centre, Round(px(p.x + tick * std::cos(p.yaw), p.y + tick * std::sin(p.yaw))), kNode, 2,
             cv::LINE_AA);
    const auto& memory = node.adaptive.memory();
    const std::string label = std::to_string(id) + " L" + std::to_string(memory.Count(memory::Store::kLongTerm)) +
                              "/S" + std::to_string(memory.Count(memory::Store::kShortTerm));
    cv::putText(image, label, centre + cv::Point(radius + 3, -radius - 3), cv::FONT_HERSHEY_SIMPLEX, 0.4, kText, 1,
                cv::LINE_AA);
  }
  // Scale bar (1 m, or 5/10 m when 1 m is under 40 px) and legend.
  double bar_m = 1.0;
  while (bar_m * size.pixels_per_m < 40.0) bar_m *= bar_m == 1.0 ? 5.0 : 2.0;
  const int bar_px = static_cast<int>(std::lround(bar_m * size.pixels_per_m));
  const cv::Point bar0(options.margin_px / 2, size.height - options.margin_px / 3);
  cv::line(image, bar0, bar0 + cv::Point(bar_px, 0), kText, 3);
  cv::putText(image, (bar_m == 1.0 ? std::string("1") : std::to_string(static_cast<int>(bar_m))) + " m",
              bar0 + cv::Point(bar_px + 6, 5), cv::FONT_HERSHEY_SIMPLEX, 0.45, kText, 1, cv::LINE_AA);
  const cv::Point at(8, 16);
  legend::LineSample(image, at, kOdometry, 2, "odometry", kText);
  legend::LineSample(image, at + cv::Point(110, 0), kVisual, 1, "visual", kText);
  legend::Text(image, "node id L<LTM>/S<STM>", at + cv::Point(200, 4), kNode);
  return EncodeImage(image, ".png", "the PNG top view");
}

void WriteTopViewPng(const map::HybridMap& map, const std::string& path, const TopViewOptions& options) {
  WriteFileAtomically(path, RenderTopViewPng(map, options));
}

}  // namespace evermap::exporting
