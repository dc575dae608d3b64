// Range frames from an MRPT rawlog (the adapter between rawlogs and the
// temporal map). The file is first validated completely by io::ScanRawlog
// (decoded in a sandboxed child process), so a truncated or corrupt rawlog
// is reported with its entry and offset before anything is used; only then
// is it decoded here.
//
// Produced frames:
//   CObservation3DRangeScan: the stored point cloud if any, else the depth
//     image projected with the camera intrinsics (every n-th pixel);
//   CObservation2DRangeScan: the valid rays as points in the sensor plane.
// Odometry: the latest CObservationOdometry, or CActionRobotMovement2D
// increments composed from the origin. Observations labelled GROUND_TRUTH*
// are never read (ground truth is for evaluation only).
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "evermap/temporal/frame.h"

namespace mrpt::obs {
class CObservation;
class CAction;
}  // namespace mrpt::obs

namespace evermap::temporal {

struct RawlogFrameOptions {
  int range_image_decimation = 4;
  uint64_t max_entries = 0;  // 0: all
};

// Turns MRPT observations, in stream order, into range frames carrying the
// latest odometry (for rawlogs, simulators and drivers alike).
class ObservationAdapter {
 public:
  explicit ObservationAdapter(RawlogFrameOptions options = {}) : options_(options) {}
  // A frame for a range observation; odometry observations update the pose;
  // anything else (and GROUND_TRUTH*) gives nullopt.
  std::optional<RangeFrame> Add(const mrpt::obs::CObservation& observation);
  // Composes the CActionRobotMovement2D odometry increments.
  void AddAction(const mrpt::obs::CAction& action);

 private:
  RawlogFrameOptions options_;
  std::optional<Pose2D> odometry_;
};

// Calls `on_frame` for every range frame in file order and returns their
// number. DataError (naming the file, entry and offset) for a corrupt or
// truncated rawlog, IoError if it cannot be read.
uint64_t ReadRangeFrames(const std::string& path, const RawlogFrameOptions& options,
                         const std::function<void(const RangeFrame&)>& on_frame);

}  // namespace evermap::temporal
