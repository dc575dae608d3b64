// Builds a TemporalMap from a stream of range frames (build step of
// `evermap temporal build`).
//
// For every frame with an odometry pose:
//   1. assignment: the nearest place within place_radius_m of the odometry
//      position (frames elsewhere, e.g. while driving, are skipped);
//   2. registration: the initial pose in the place frame is the odometry
//      pose relative to the place pose; the first frame of a place becomes
//      its reference cloud (voxel-downsampled), later frames are aligned to
//      it by planar ICP (registration.h), falling back to odometry when ICP
//      is rejected;
//   3. insertion: the cloud and the sensor origin, moved into the place
//      frame, are ray cast into the place's spectral octree.
// Ground truth never enters here: only odometry and range data.
#pragma once

#include <memory>
#include <vector>

#include "evermap/temporal/frame.h"
#include "evermap/temporal/place_map.h"
#include "evermap/temporal/registration.h"
#include "evermap/temporal/temporal_map.h"

namespace evermap::temporal {

struct FrameOutcome {
  int place = -1;           // index into the places, -1 if skipped
  bool registered = false;  // ICP accepted
  IcpResult icp;
  Pose2D pose;              // robot pose in the place frame used for insertion
};

// Moves robot-frame points by a place-frame robot pose.
Cloud TransformCloud(const Cloud& points_robot, const Pose2D& pose);

class TemporalMapBuilder {
 public:
  // ConfigError for invalid options or no places.
  TemporalMapBuilder(std::vector<PlaceDef> places, OctreeOptions octree, RegistrationOptions registration);
  ~TemporalMapBuilder();

  FrameOutcome Add(const RangeFrame& frame);
  // Index of the nearest place within place_radius_m of `odometry`, or -1.
  int AssignPlace(const Pose2D& odometry) const;
  TemporalMap Finish() const;

  const std::vector<PlaceMapBuilder>& places() const { return builders_; }

 private:
  OctreeOptions octree_;
  RegistrationOptions registration_;
  std::vector<PlaceDef> defs_;  // the places, as given
  std::vector<PlaceMapBuilder> builders_;
  std::vector<std::unique_ptr<PointIndex>> references_;
};

}  // namespace evermap::temporal
