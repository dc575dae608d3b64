// Metrics of a driven trajectory (Dayoub et al. §5, eq. 5-7), as pure
// functions over planar points in driving order.
//
//   length          L = sum_i |p(i+1) - p(i)|                    (eq. 5)
//   bending energy  B_E = (1/n) sum_i k(i)^2                     (eq. 7)
//   lateral         distance of the trajectory to a reference path
//
// The paper writes the curvature for a graph y = f(x) (eq. 6), which a path
// that turns back on itself is not. Here the path is first resampled at equal
// arc-length steps ds (ResampleByArcLength) and the curvature at each interior
// sample is the turning angle there divided by ds: k(i) = |wrap(phi(i) -
// phi(i-1))| / ds, phi the direction of each step. On a circle of radius r
// this gives 2 asin(ds / 2r) / ds -> 1/r, on a straight line 0, and the figure
// does not depend on how densely the robot logged its poses. The lateral
// deviation is likewise taken over the resampled trajectory, so a robot that
// stood still for a while is not counted many times.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "evermap/core/pose2d.h"

namespace evermap::navigation {

struct Point2 {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const Point2&, const Point2&) = default;
};

struct MetricOptions {
  double resample_step_m = 0.05;  // ds, in (0, 10] m
  std::optional<std::string> Validate() const;
};

// Eq. 5 over the points as given (no resampling).
double TrajectoryLength(std::span<const Point2> points);

// Points every `step_m` of arc length from the first point along the
// polyline (the last point is kept when it is more than half a step beyond
// the previous sample). Repeated points add no length. Fewer than 2 distinct
// points give the input back. std::invalid_argument for a step that
// MetricOptions::Validate rejects (not in (0, 10] m).
std::vector<Point2> ResampleByArcLength(std::span<const Point2> points, double step_m);

// Eq. 7 with the curvature above; 0 for paths shorter than 3 samples.
double BendingEnergy(std::span<const Point2> points, const MetricOptions& options = {});

struct LateralDeviation {
  double mean_m = 0.0;
  double max_m = 0.0;
};
// Distance of every resampled trajectory point to the reference polyline
// (the nearest point on any of its segments). std::invalid_argument for an
// empty reference.
LateralDeviation LateralDeviationFrom(std::span<const Point2> trajectory, std::span<const Point2> reference,
                                      const MetricOptions& options = {});

// The positions of poses, e.g. an odometry or ground-truth trajectory.
std::vector<Point2> Positions(std::span<const Pose2D> poses);

}  // namespace evermap::navigation
