// Turns simulated sensor data into MRPT's own observation classes, so the
// rawlogs the simulator writes are standard (rawlog-edit, RawLogViewer).
// Private to the sim module.
#pragma once

#include <random>
#include <string>
#include <vector>

#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/obs/CObservationComment.h>
#include <mrpt/obs/CObservationImage.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRange.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <opencv2/core/mat.hpp>

#include "evermap/core/time.h"
#include "evermap/sim/odometry_noise.h"
#include "evermap/sim/renderer.h"
#include "evermap/sim/rig_options.h"

namespace evermap::sim::detail {

mrpt::Clock::time_point ToTimePoint(Ticks t);

// Label of the ground-truth pose (CObservationRobotPose) and of the
// ground-truth place name (CObservationComment) in simulator rawlogs.
inline constexpr const char* kGroundTruthLabel = "GROUND_TRUTH";
inline constexpr const char* kPlaceLabel = "GROUND_TRUTH_PLACE";

mrpt::obs::CObservationImage::Ptr MakePanorama(const cv::Mat& bgr, Ticks t, const PanoramaOptions& o);
// Adds the depth noise of RgbdOptions (sigma = k z^2) and quantises to mm.
mrpt::obs::CObservation3DRangeScan::Ptr MakeRgbd(const RgbdFrame& frame, Ticks t, const RgbdOptions& o,
                                                 std::mt19937_64& rng);
mrpt::obs::CObservationRange::Ptr MakeSonar(const std::vector<double>& ranges, Ticks t,
                                            const SonarOptions& o);
mrpt::obs::CObservation2DRangeScan::Ptr MakeLaser(const std::vector<double>& ranges, Ticks t,
                                                  const LaserOptions& o);
mrpt::obs::CObservationOdometry::Ptr MakeOdometry(const Pose2& odometry, double v_mps, double w_rad_s,
                                                  Ticks t, const std::string& label);
mrpt::obs::CObservationRobotPose::Ptr MakeGroundTruth(const Pose2& pose, Ticks t);
mrpt::obs::CObservationComment::Ptr MakePlaceLabel(const std::string& place, Ticks t);

}  // namespace evermap::sim::detail
