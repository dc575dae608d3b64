// The two forms of an MRPT rawlog, for tests that need the same run in both:
// plain observations (odometry as CObservationOdometry poses, what the
// simulator records) and action / sensory-frame pairs (odometry as
// CActionRobotMovement2D increments, most of MRPT's datasets).
#pragma once

#include <cstdint>
#include <filesystem>

namespace evermap::testing {

// Rewrites the plain-observation rawlog `in` as action / sensory-frame pairs
// in `out`: every CObservationOdometry becomes an action whose increment
// moves the previous odometry pose (the origin at first) to it; the
// observations between two odometry readings form one sensory frame, ground
// truth included. Returns the number of actions written.
uint64_t WriteAsActionRawlog(const std::filesystem::path& in, const std::filesystem::path& out);

}  // namespace evermap::testing
