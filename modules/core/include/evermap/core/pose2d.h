// Planar poses and angles, shared by every module that works on the floor
// plane (the map's pose graph, the temporal map's places and registration,
// the simulator's odometry). x, y in metres, yaw in radians counter-clockwise
// about +z. Composition follows MRPT's CPose2D: Compose(a, b) is b expressed
// in a's frame, moved into a's parent frame (a (+) b).
#pragma once

#include <string_view>

#include "evermap/core/angles.h"

namespace evermap {

class ByteReader;
class ByteWriter;

struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;  // radians; the operations below wrap it into [-pi, pi) (WrapToPi)
  friend bool operator==(const Pose2D&, const Pose2D&) = default;
};

// a (+) b.
Pose2D Compose(const Pose2D& a, const Pose2D& b);
// (-)a: Compose(a, Inverse(a)) is the identity.
Pose2D Inverse(const Pose2D& a);
// b relative to a: Compose(Inverse(a), b), so Compose(a, Between(a, b)) == b.
Pose2D Between(const Pose2D& a, const Pose2D& b);
// Euclidean distance of the positions.
double Distance(const Pose2D& a, const Pose2D& b);
// Whether x, y and yaw are all finite.
bool IsFinite(const Pose2D& p);

// Binary form (byte_io.h): x, y, yaw as three F64.
void WritePose2D(ByteWriter& out, const Pose2D& p);
// Reads WritePose2D's form. A non-finite value fails `in` at its offset with
// "<what> x|y|yaw is not finite".
Pose2D ReadPose2D(ByteReader& in, std::string_view what);

}  // namespace evermap
