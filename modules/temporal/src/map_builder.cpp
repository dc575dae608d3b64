#include "evermap/temporal/map_builder.h"

#include <cmath>

#include "evermap/core/error.h"
#include "evermap/core/options.h"

namespace evermap::temporal {

Cloud TransformCloud(const Cloud& points, const Pose2D& pose) {
  const Eigen::Isometry3f t = ToIsometry(pose).cast<float>();
  Cloud out;
  out.reserve(points.size());
  for (const Eigen::Vector3f& p : points) out.push_back(t * p);
  return out;
}

TemporalMapBuilder::TemporalMapBuilder(std::vector<PlaceDef> places, OctreeOptions octree,
                                       RegistrationOptions registration)
    : octree_(octree), registration_(registration) {
  config::ThrowIfInvalid(octree_, "temporal octree options");
  config::ThrowIfInvalid(registration_, "temporal registration options");
  if (places.empty()) throw ConfigError("temporal map: no places");
  defs_ = places;
  for (PlaceDef& p : places) builders_.emplace_back(std::move(p), octree_);
  references_.resize(builders_.size());
}

TemporalMapBuilder::~TemporalMapBuilder() = default;

int TemporalMapBuilder::AssignPlace(const Pose2D& odo) const {
  return NearestPlaceWithin(defs_, odo, registration_.place_radius_m);
}

FrameOutcome TemporalMapBuilder::Add(const RangeFrame& frame) {
  FrameOutcome out;
  if (!frame.odometry || frame.points_sensor.empty()) return out;
  out.place = AssignPlace(*frame.odometry);
  if (out.place < 0) return out;
  PlaceMapBuilder& b = builders_[static_cast<size_t>(out.place)];
  const Cloud robot = frame.PointsOnRobot();
  Pose2D pose = Between(b.def().pose, *frame.odometry);
  if (!b.has_reference()) {
    b.SetReference(VoxelDownsample(TransformCloud(robot, pose), registration_.reference_voxel_m));
    references_[static_cast<size_t>(out.place)] = std::make_unique<PointIndex>(b.reference_cloud());
  } else if (registration_.icp) {
    out.icp = AlignPlanar(*references_[static_cast<size_t>(out.place)], robot, pose, registration_);
    out.registered = out.icp.converged;
    pose = out.icp.pose;
  }
  out.pose = pose;
  const Cloud placed = TransformCloud(robot, pose);
  const Eigen::Vector3f origin =
      (ToIsometry(pose) * frame.sensor_on_robot.translation()).cast<float>();
  b.Insert(frame.stamp, origin, placed, out.registered);
  return out;
}

TemporalMap TemporalMapBuilder::Finish() const {
  TemporalMap map;
  map.octree = octree_;
  for (const PlaceMapBuilder& b : builders_) map.places.push_back(b.Finish());
  return map;
}

}  // namespace evermap::temporal
