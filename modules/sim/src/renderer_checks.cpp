#include "renderer_checks.h"

#include <cmath>
#include <string>

#include "evermap/core/error.h"
#include "evermap/core/options.h"
#include "evermap/core/text.h"

namespace evermap::sim {
namespace {

std::string Num(double v) { return config::FormatNumber(v); }

std::string Interval(double lo, double hi) { return "[" + FormatFixed(lo, 1) + ", " + FormatFixed(hi, 1) + "]"; }

}  // namespace

namespace internal {

Eigen::AlignedBox3d PoseRegionOf(const Scene& scene) {
  Eigen::AlignedBox3d box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  if (!scene.boxes.empty()) box.setEmpty();
  for (const Box& b : scene.boxes) {
    // The extent of a box rotated by yaw about z.
    const double c = std::abs(std::cos(b.yaw)), s = std::abs(std::sin(b.yaw));
    const Eigen::Vector3d half(c * b.half_size.x() + s * b.half_size.y(), s * b.half_size.x() + c * b.half_size.y(),
                               b.half_size.z());
    box.extend(b.centre - half);
    box.extend(b.centre + half);
  }
  const Eigen::Vector3d margin = Eigen::Vector3d::Constant(Renderer::kPoseMarginM);
  return Eigen::AlignedBox3d(box.min() - margin, box.max() + margin);
}

void CheckMaxRange(double max_range_m, const char* what) {
  if (!(max_range_m > 0)) throw DataError(std::string(what) + " " + Num(max_range_m) + ": expected a range > 0 m");
}

void CheckRays(const Renderer& renderer, const std::vector<Ray>& rays) {
  for (std::size_t i = 0; i < rays.size(); ++i) {
    if (!rays[i].direction.allFinite()) throw DataError("ray " + std::to_string(i) + ": direction is not finite");
    renderer.CheckPosition(rays[i].origin, "ray " + std::to_string(i) + " origin");
  }
}

}  // namespace internal

void Renderer::CheckPosition(const Eigen::Vector3d& p, const std::string& what) const {
  const Eigen::AlignedBox3d& r = pose_region_;
  const std::string shown = "(" + Num(p.x()) + ", " + Num(p.y()) + ", " + Num(p.z()) + ") m";
  if (!p.allFinite()) throw DataError(what + ": position " + shown + " is not finite");
  if (!r.contains(p)) {
    throw DataError(what + ": position " + shown + " is outside the region the simulator renders: x in " +
                    Interval(r.min().x(), r.max().x()) + ", y in " + Interval(r.min().y(), r.max().y()) +
                    ", z in " + Interval(r.min().z(), r.max().z()) + " m (the world's bounding box plus " +
                    Num(kPoseMarginM) + " m)");
  }
}

void Renderer::CheckPose(const Eigen::Isometry3d& pose, const std::string& what) const {
  if (!pose.linear().allFinite()) throw DataError(what + ": the orientation is not finite");
  CheckPosition(pose.translation(), what);
}

}  // namespace evermap::sim
