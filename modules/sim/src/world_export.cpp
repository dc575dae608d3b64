#include "evermap/sim/world_export.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/opengl/CBox.h>
#include <mrpt/opengl/CSetOfLines.h>
#include <mrpt/opengl/CText.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/serialization/CArchive.h>
#include <opencv2/imgproc.hpp>

namespace evermap::sim {
namespace {

// Boxes whose top is at or above this height are ceiling: left out of views from above.
bool IsCeiling(const Box& box) { return box.centre.z() - box.half_size.z() > 2.5; }

uint8_t ToByte(float v) { return static_cast<uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); }

}  // namespace

std::vector<std::uint8_t> EncodeScene3D(const World& world, const Scene& scene) {
  mrpt::opengl::COpenGLScene gl;
  for (const Box& box : scene.boxes) {
    if (IsCeiling(box)) continue;
    const Eigen::Vector3d& h = box.half_size;
    auto obj = mrpt::opengl::CBox::Create(mrpt::math::TPoint3D(-h.x(), -h.y(), -h.z()),
                                          mrpt::math::TPoint3D(h.x(), h.y(), h.z()));
    obj->setPose(mrpt::poses::CPose3D(box.centre.x(), box.centre.y(), box.centre.z(), box.yaw, 0, 0));
    obj->setColor_u8(ToByte(box.material.albedo.x()), ToByte(box.material.albedo.y()),
                     ToByte(box.material.albedo.z()));
    obj->setName(world.ObjectName(box.object_id));
    gl.insert(obj);
  }
  auto route = mrpt::opengl::CSetOfLines::Create();
  route->setColor_u8(230, 30, 30);
  route->setLineWidth(3.0f);
  const auto& nodes = world.route();
  for (size_t i = 0; i < nodes.size(); ++i) {
    const auto& a = nodes[i].xy;
    const auto& b = nodes[(i + 1) % nodes.size()].xy;
    route->appendLine(a.x(), a.y(), 0.02, b.x(), b.y(), 0.02);
  }
  gl.insert(route);
  for (const Place& place : world.places()) {
    // A small cube (MRPT 2.5's CSphere is misaligned under make_shared: UBSan).
    auto marker = mrpt::opengl::CBox::Create(mrpt::math::TPoint3D(-0.12, -0.12, 0.0),
                                             mrpt::math::TPoint3D(0.12, 0.12, 0.24));
    marker->setLocation(place.xy.x(), place.xy.y(), 0.0);
    marker->setColor_u8(30, 90, 230);
    gl.insert(marker);
    auto label = mrpt::opengl::CText::Create(place.name);
    label->setLocation(place.xy.x(), place.xy.y(), 0.5);
    gl.insert(label);
  }
  mrpt::io::CMemoryStream stream;
  auto archive = mrpt::serialization::archiveFrom(stream);
  archive << gl;
  const auto* data = static_cast<const std::uint8_t*>(stream.getRawBufferData());
  return {data, data + stream.getTotalBytesCount()};
}

cv::Mat DrawFloorPlan(const World& world, const Scene& scene, double pixels_per_m) {
  const Eigen::Vector2d lo = world.floor_min() - Eigen::Vector2d::Constant(0.5);
  const Eigen::Vector2d hi = world.floor_max() + Eigen::Vector2d::Constant(0.5);
  const int width = static_cast<int>(std::ceil((hi.x() - lo.x()) * pixels_per_m));
  const int height = static_cast<int>(std::ceil((hi.y() - lo.y()) * pixels_per_m));
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(250, 250, 250));
  auto px = [&](const Eigen::Vector2d& p) {
    return cv::Point2f(static_cast<float>((p.x() - lo.x()) * pixels_per_m),
                       static_cast<float>((hi.y() - p.y()) * pixels_per_m));
  };
  // Lower boxes first, so taller ones (walls, shelves) stay visible on top.
  std::vector<size_t> order(scene.boxes.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return scene.boxes[a].centre.z() + scene.boxes[a].half_size.z() <
           scene.boxes[b].centre.z() + scene.boxes[b].half_size.z();
  });
  for (size_t i : order) {
    const Box& box = scene.boxes[i];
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
  for (const Place& place : world.places()) {
    const cv::Point2f p = px(place.xy);
    cv::circle(image, p, 7, cv::Scalar(200, 90, 30), 2, cv::LINE_AA);
    const Eigen::Vector2d tip = place.xy + 0.4 * Eigen::Vector2d(std::cos(place.yaw), std::sin(place.yaw));
    cv::arrowedLine(image, p, px(tip), cv::Scalar(200, 90, 30), 2, cv::LINE_AA, 0, 0.3);
    cv::putText(image, place.name, p + cv::Point2f(9, 14), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(160, 60, 20), 1, cv::LINE_AA);
  }
  return image;
}

}  // namespace evermap::sim
