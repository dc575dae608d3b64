// Range frames from an observation source (the adapter between observation
// streams - rawlog files, the simulator, drivers - and the temporal map;
// io/observation_source.h applies the odometry policy and keeps ground truth
// away from here).
//
// Produced frames:
//   CObservation3DRangeScan: the stored point cloud if any, else the depth
//     image projected with the camera intrinsics (every n-th pixel);
//   CObservation2DRangeScan: the valid rays as points in the sensor plane.
// Each frame carries the source's latest odometry pose.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "evermap/temporal/frame.h"

namespace mrpt::obs {
class CObservation;
}  // namespace mrpt::obs

namespace evermap::io {
class ObservationSource;
}

namespace evermap::temporal {

struct RangeFrameOptions {
  int range_image_decimation = 4;  // every n-th pixel of a depth image, >= 1
  std::optional<std::string> Validate() const;
};

// A range frame for a range observation taken at `odometry`; nullopt for
// any other observation.
std::optional<RangeFrame> RangeFrameOf(const mrpt::obs::CObservation& observation,
                                       const std::optional<Pose2D>& odometry,
                                       const RangeFrameOptions& options = {});

// Runs the source once, calling `on_frame` for every range frame in stream
// order, and returns their number. The source's errors (DataError naming the
// file, entry and offset for a corrupt rawlog; IoError) propagate.
uint64_t ReadRangeFrames(io::ObservationSource& source, const RangeFrameOptions& options,
                         const std::function<void(const RangeFrame&)>& on_frame);

}  // namespace evermap::temporal
