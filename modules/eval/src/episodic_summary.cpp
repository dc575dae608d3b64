#include "evermap/eval/episodic_summary.h"

#include <algorithm>
#include <cmath>

namespace evermap::eval {
namespace {

// Least-squares slope of y against x and the half-width of its 95 %
// interval (Student t approximated by 2.0 for the sample sizes here; 0
// interval for fewer than 3 points).
std::pair<double, double> Slope(const std::vector<double>& x, const std::vector<double>& y) {
  const size_t n = x.size();
  if (n < 2) return {0.0, 0.0};
  const MeanStd mx = MeanAndStd(x), my = MeanAndStd(y);
  double sxx = 0.0, sxy = 0.0;
  for (size_t i = 0; i < n; ++i) {
    sxx += (x[i] - mx.mean) * (x[i] - mx.mean);
    sxy += (x[i] - mx.mean) * (y[i] - my.mean);
  }
  if (sxx <= 0.0) return {0.0, 0.0};
  const double b = sxy / sxx;
  if (n < 3) return {b, 0.0};
  double sse = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double r = y[i] - (my.mean + b * (x[i] - mx.mean));
    sse += r * r;
  }
  const double se = std::sqrt(sse / static_cast<double>(n - 2) / sxx);
  const double t = n > 30 ? 2.0 : 2.0 + 4.0 / static_cast<double>(n);  // close to t(0.975, n-2) for n >= 5
  return {b, t * se};
}

RobotSummary SummariseRobot(const EpisodicResult& result, Robot robot, Ticks from) {
  RobotSummary s;
  s.robot = robot;
  std::vector<double> best, path, length, bending, lateral, duration, days;
  for (const EpisodicRun& r : result.runs) {
    if (r.robot != robot) continue;
    ++s.runs_all;
    if (r.failed()) ++s.failed;
    if (r.start < from) continue;
    ++s.runs;
    const SimNavigationRun& run = r.run;
    if (run.reached_goal) ++s.runs_reached_goal;
    s.collisions += run.metrics.collisions;
    s.avoidance_manoeuvres += run.metrics.avoidance_manoeuvres;
    for (const navigation::NodeScore& n : run.metrics.nodes) best.push_back(n.best_similarity);
    path.push_back(run.metrics.path_similarity_mean);
    length.push_back(run.metrics.length_m);
    bending.push_back(run.metrics.bending_energy);
    lateral.push_back(run.metrics.lateral_mean_m);
    duration.push_back(run.metrics.duration_s);
    days.push_back(TicksToSeconds(r.start - result.teach_time) / 86400.0);
    s.lateral_max_m = std::max(s.lateral_max_m, run.metrics.lateral_max_m);
  }
  const MeanStd b = MeanAndStd(best), p = MeanAndStd(path), l = MeanAndStd(length), e = MeanAndStd(bending);
  s.best_view_similarity_mean = b.mean;
  s.best_view_similarity_std = b.std;
  s.path_similarity_mean = p.mean;
  s.path_similarity_std = p.std;
  s.length_mean_m = l.mean;
  s.length_std_m = l.std;
  s.length_cv = l.mean > 0 ? l.std / l.mean : 0.0;
  s.bending_energy_mean = e.mean;
  s.bending_energy_std = e.std;
  s.lateral_mean_m = MeanAndStd(lateral).mean;
  s.duration_mean_s = MeanAndStd(duration).mean;
  const auto [slope, ci] = Slope(days, length);
  s.length_slope_m_per_week = 7.0 * slope;
  s.length_slope_ci95_m_per_week = 7.0 * ci;
  s.length_trend_flat = std::abs(slope) <= ci;
  return s;
}

}  // namespace

MeanStd MeanAndStd(const std::vector<double>& values) {
  MeanStd out;
  if (values.empty()) return out;
  double sum = 0.0;
  for (double v : values) sum += v;
  out.mean = sum / static_cast<double>(values.size());
  if (values.size() < 2) return out;
  double ss = 0.0;
  for (double v : values) ss += (v - out.mean) * (v - out.mean);
  out.std = std::sqrt(ss / static_cast<double>(values.size() - 1));
  return out;
}

EpisodicSummary Summarise(const EpisodicResult& result, Ticks week_one_end) {
  EpisodicSummary s;
  s.counted_from = week_one_end;
  s.static_robot = SummariseRobot(result, Robot::kStatic, week_one_end);
  s.adaptive_robot = SummariseRobot(result, Robot::kAdaptive, week_one_end);
  if (s.static_robot.best_view_similarity_mean > 0) {
    s.best_view_ratio = s.adaptive_robot.best_view_similarity_mean / s.static_robot.best_view_similarity_mean;
  }
  if (s.static_robot.path_similarity_mean > 0) {
    s.path_ratio = s.adaptive_robot.path_similarity_mean / s.static_robot.path_similarity_mean;
  }
  return s;
}

}  // namespace evermap::eval
