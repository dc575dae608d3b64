// The simulated world as a floor plan PNG (see world_export.h), drawn with OpenCV.
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "evermap/core/atomic_file.h"
#include "evermap/export/image_file.h"
#include "evermap/export/world_export.h"
#include "legend.h"
#include "world_box.h"

namespace evermap::exporting {
namespace {

// World metres -> plan pixels: x to the right, y up, 0.5 m margin.
struct PlanFrame {
  Eigen::Vector2d lo, hi;
  double pixels_per_m;
  PlanFrame(const sim::World& world, double ppm)
      : lo(world.floor_min() - Eigen::Vector2d::Constant(0.5)),
        hi(world.floor_max() + Eigen::Vector2d::Constant(0.5)),
        pixels_per_m(ppm) {}
  cv::Point2f operator()(const Eigen::Vector2d& p) const {
    return cv::Point2f(static_cast<float>((p.x() - lo.x()) * pixels_per_m),
                       static_cast<float>((hi.y() - p.y()) * pixels_per_m));
  }
};

cv::Mat DrawFloorPlan(const sim::World& world, const sim::Scene& scene, double pixels_per_m) {
  const PlanFrame px(world, pixels_per_m);
  const int width = static_cast<int>(std::ceil((px.hi.x() - px.lo.x()) * pixels_per_m));
  const int height = static_cast<int>(std::ceil((px.hi.y() - px.lo.y()) * pixels_per_m));
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(250, 250, 250));
  // Lower boxes first, so taller ones (walls, shelves) stay visible on top.
  std::vector<size_t> order(scene.boxes.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return scene.boxes[a].centre.z() + scene.boxes[a].half_size.z() <
           scene.boxes[b].centre.z() + scene.boxes[b].half_size.z();
  });
  for (size_t i : order) {
    const sim::Box& box = scene.boxes[i];
    if (IsCeiling(box) || box.centre.z() + box.half_size.z() <= 0.01) continue;
    const double c = std::cos(box.yaw), s = std::sin(box.yaw);
    std::vector<cv::Point> corners;
    for (const auto& [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      const Eigen::Vector2d local(sx * box.half_size.x(), sy * box.half_size.y());
      const Eigen::Vector2d world_xy = box.centre.head<2>() + Eigen::Vector2d(c * local.x() - s * local.y(),
                                                                            s * local.x() + c * local.y());
      corners.push_back(px(world_xy));
    }
    const Eigen::Vector3f& a = box.material.albedo;
    cv::fillConvexPoly(image, corners, cv::Scalar(ToByte(a.z()), ToByte(a.y()), ToByte(a.x())), cv::LINE_AA);
    cv::polylines(image, corners, true, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  }
  const auto& nodes = world.route();
  for (size_t i = 0; i < nodes.size(); ++i) {
    cv::line(image, px(nodes[i].xy), px(nodes[(i + 1) % nodes.size()].xy), cv::Scalar(40, 40, 220), 2,
             cv::LINE_AA);
  }
  for (size_t i = 0; i < nodes.size(); ++i) {
    cv::circle(image, px(nodes[i].xy), 6, cv::Scalar(40, 40, 220), cv::FILLED, cv::LINE_AA);
    cv::putText(image, std::to_string(i + 1), px(nodes[i].xy) + cv::Point2f(7, -7), cv::FONT_HERSHEY_SIMPLEX,
                0.45, cv::Scalar(40, 40, 220), 1, cv::LINE_AA);
  }
  for (const sim::Place& place : world.places()) {
    const cv::Point2f p = px(place.xy);
    cv::circle(image, p, 7, cv::Scalar(200, 90, 30), 2, cv::LINE_AA);
    const Eigen::Vector2d tip = place.xy + 0.4 * Eigen::Vector2d(std::cos(place.yaw), std::sin(place.yaw));
    cv::arrowedLine(image, p, px(tip), cv::Scalar(200, 90, 30), 2, cv::LINE_AA, 0, 0.3);
    cv::putText(image, place.name, p + cv::Point2f(9, 14), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(160, 60, 20), 1, cv::LINE_AA);
  }
  return image;
}

cv::Scalar Bgr(const std::array<uint8_t, 3>& rgb) { return cv::Scalar(rgb[2], rgb[1], rgb[0]); }

}  // namespace

std::vector<uint8_t> RenderPathsPng(const sim::World& world, const sim::Scene& scene,
                                    const std::vector<PlanPath>& paths, const std::string& title,
                                    double pixels_per_m) {
  cv::Mat plan = DrawFloorPlan(world, scene, pixels_per_m);
  const PlanFrame px(world, pixels_per_m);
  for (const PlanPath& path : paths) {
    std::vector<cv::Point> line;
    for (const Eigen::Vector2d& p : path.points) line.push_back(px(p));
    if (line.size() >= 2) cv::polylines(plan, line, false, Bgr(path.rgb), path.thickness, cv::LINE_AA);
    if (path.mark_end && !line.empty()) cv::circle(plan, line.back(), 4, Bgr(path.rgb), cv::FILLED, cv::LINE_AA);
  }
  int labelled = 0;
  for (const PlanPath& path : paths) labelled += path.label.empty() ? 0 : 1;
  const int per_row = 3;
  const int rows = (title.empty() ? 0 : 1) + (labelled + per_row - 1) / per_row;
  const cv::Mat out = legend::WithBand(plan, 10 + 20 * std::max(rows, 1), [&](cv::Mat& image, int top) {
    int row = 0;
    if (!title.empty()) legend::Text(image, title, cv::Point(10, top + 18 + 20 * row++), cv::Scalar(20, 20, 20));
    int column = 0;
    for (const PlanPath& path : paths) {
      if (path.label.empty()) continue;
      legend::LineSample(image, cv::Point(10 + 200 * column, top + 14 + 20 * row), Bgr(path.rgb), path.thickness,
                         path.label, cv::Scalar(20, 20, 20));
      if (++column == per_row) {
        column = 0;
        ++row;
      }
    }
  });
  return EncodeImage(out, ".png", "the path plan");
}

void WritePathsPng(const sim::World& world, const sim::Scene& scene, const std::vector<PlanPath>& paths,
                   const std::string& path, const std::string& title, double pixels_per_m) {
  WriteFileAtomically(path, RenderPathsPng(world, scene, paths, title, pixels_per_m));
}

std::vector<uint8_t> RenderFloorPlanPng(const sim::World& world, const sim::Scene& scene, double pixels_per_m) {
  return EncodeImage(DrawFloorPlan(world, scene, pixels_per_m), ".png", "the floor plan");
}

void WriteFloorPlanPng(const sim::World& world, const sim::Scene& scene, const std::string& path,
                       double pixels_per_m) {
  WriteFileAtomically(path, RenderFloorPlanPng(world, scene, pixels_per_m));
}

}  // namespace evermap::exporting
