#include "evermap/navigation/trajectory_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "evermap/core/angles.h"
#include "evermap/core/options.h"

namespace evermap::navigation {
namespace {

double Dist(const Point2& a, const Point2& b) { return std::hypot(b.x - a.x, b.y - a.y); }

double DistanceToSegment(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  if (len2 == 0.0) return Dist(p, a);
  const double s = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0);
  return Dist(p, {a.x + s * dx, a.y + s * dy});
}

void CheckStep(double step_m) {
  if (auto error = MetricOptions{step_m}.Validate()) throw std::invalid_argument("trajectory metrics: " + *error);
}

}  // namespace

std::optional<std::string> MetricOptions::Validate() const {
  config::Validator v;
  v.CheckRange("resample_step_m", resample_step_m, config::Range::OpenClosed(0.0, 10.0));
  return v.Error();
}

double TrajectoryLength(std::span<const Point2> points) {
  double length = 0.0;
  for (size_t i = 1; i < points.size(); ++i) length += Dist(points[i - 1], points[i]);
  return length;
}

std::vector<Point2> ResampleByArcLength(std::span<const Point2> points, double step_m) {
  CheckStep(step_m);
  if (points.size() < 2 || TrajectoryLength(points) == 0.0) return {points.begin(), points.end()};
  std::vector<Point2> out{points.front()};
  double to_next = step_m;  // arc length still to go to the next sample
  for (size_t i = 1; i < points.size(); ++i) {
    Point2 a = points[i - 1];
    const Point2& b = points[i];
    double segment = Dist(a, b);
    while (segment >= to_next) {
      const double s = to_next / segment;
      a = {a.x + s * (b.x - a.x), a.y + s * (b.y - a.y)};
      out.push_back(a);
      segment -= to_next;
      to_next = step_m;
    }
    to_next -= segment;
  }
  // What is left after the last sample: keep the end if it is most of a step.
  if (step_m - to_next > 0.5 * step_m) out.push_back(points.back());
  return out;
}

double BendingEnergy(std::span<const Point2> points, const MetricOptions& options) {
  const std::vector<Point2> p = ResampleByArcLength(points, options.resample_step_m);
  if (p.size() < 3) return 0.0;
  double sum = 0.0;
  size_t n = 0;
  for (size_t i = 1; i + 1 < p.size(); ++i) {
    const double before = std::atan2(p[i].y - p[i - 1].y, p[i].x - p[i - 1].x);
    const double after = std::atan2(p[i + 1].y - p[i].y, p[i + 1].x - p[i].x);
    // The arc length around sample i (the last step may be shorter).
    const double ds = 0.5 * (Dist(p[i - 1], p[i]) + Dist(p[i], p[i + 1]));
    const double k = std::abs(WrapToPi(after - before)) / ds;
    sum += k * k;
    ++n;
  }
  return sum / static_cast<double>(n);
}

LateralDeviation LateralDeviationFrom(std::span<const Point2> trajectory, std::span<const Point2> reference,
                                      const MetricOptions& options) {
  if (reference.empty()) throw std::invalid_argument("LateralDeviationFrom: empty reference path");
  const std::vector<Point2> p = ResampleByArcLength(trajectory, options.resample_step_m);
  LateralDeviation out;
  if (p.empty()) return out;
  double sum = 0.0;
  for (const Point2& q : p) {
    double d = reference.size() == 1 ? Dist(q, reference[0]) : std::numeric_limits<double>::infinity();
    for (size_t i = 1; i < reference.size(); ++i) d = std::min(d, DistanceToSegment(q, reference[i - 1], reference[i]));
    sum += d;
    out.max_m = std::max(out.max_m, d);
  }
  out.mean_m = sum / static_cast<double>(p.size());
  return out;
}

std::vector<Point2> Positions(std::span<const Pose2D> poses) {
  std::vector<Point2> out;
  out.reserve(poses.size());
  for (const Pose2D& p : poses) out.push_back({p.x, p.y});
  return out;
}

}  // namespace evermap::navigation
