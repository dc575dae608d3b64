// A planar pose (x, y in metres, yaw in radians, counter-clockwise), the
// value type of the map's global level. Composition follows MRPT's CPose2D
// (a (+) b: b expressed in a's frame, then moved into a's parent frame).
#pragma once

namespace evermap::map {

struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;  // radians, kept in [-pi, pi) by the operations below
  friend bool operator==(const Pose2D&, const Pose2D&) = default;
};

// a (+) b.
Pose2D Compose(const Pose2D& a, const Pose2D& b);
// (-)a: the inverse, so Compose(a, Inverse(a)) is the identity.
Pose2D Inverse(const Pose2D& a);
// b relative to a: Compose(Inverse(a), b).
Pose2D Between(const Pose2D& a, const Pose2D& b);
// Euclidean distance of the positions.
double Distance(const Pose2D& a, const Pose2D& b);

}  // namespace evermap::map
