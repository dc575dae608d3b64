#include "evermap/core/pose2d.h"

#include <cmath>
#include <string>

#include "evermap/core/byte_io.h"

namespace evermap {

Pose2D Compose(const Pose2D& a, const Pose2D& b) {
  const double c = std::cos(a.yaw);
  const double s = std::sin(a.yaw);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, WrapToPi(a.yaw + b.yaw)};
}

Pose2D Inverse(const Pose2D& a) {
  const double c = std::cos(a.yaw);
  const double s = std::sin(a.yaw);
  return {-c * a.x - s * a.y, s * a.x - c * a.y, WrapToPi(-a.yaw)};
}

Pose2D Between(const Pose2D& a, const Pose2D& b) { return Compose(Inverse(a), b); }

double Distance(const Pose2D& a, const Pose2D& b) { return std::hypot(b.x - a.x, b.y - a.y); }

bool IsFinite(const Pose2D& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw); }

void WritePose2D(ByteWriter& out, const Pose2D& p) {
  out.F64(p.x);
  out.F64(p.y);
  out.F64(p.yaw);
}

Pose2D ReadPose2D(ByteReader& in, std::string_view what) {
  const auto read = [&](const char* field) {
    const size_t at = in.offset();
    const double v = in.F64();
    if (!std::isfinite(v)) in.FailAt(at, std::string(what) + " " + field + " is not finite");
    return v;
  };
  Pose2D p;
  p.x = read("x");
  p.y = read("y");
  p.yaw = read("yaw");
  return p;
}

}  // namespace evermap
