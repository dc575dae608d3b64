// The episodic experiment's figures (issue 15 item 2), as pure functions of
// its result: per robot, over the runs after the first week (when the memory
// has had time to promote features: with n = 3 STM stages a feature needs
// four sightings), the paper's figures - the similarity of each node's best
// view of the run (Fig. 8; mean +- std over runs x nodes), the trajectory
// length (Fig. 9) and bending energy - plus the similarity along the whole
// path (every panorama of the run against the leg's current node), lateral
// deviation, goals reached, collisions; and whether the length trends over
// time (least-squares slope against days with its 95 % interval; "flat" when
// the interval contains 0).
#pragma once

#include <string>
#include <vector>

#include "evermap/eval/episodic_experiment.h"

namespace evermap::eval {

struct RobotSummary {
  Robot robot = Robot::kStatic;
  int runs = 0;                      // counted (after week 1)
  int runs_all = 0;                  // every run of the robot
  int runs_reached_goal = 0;         // of the counted runs
  int failed = 0;                    // of every run: collision, lost, timeout, short of the goal
  int collisions = 0;                // of the counted runs
  int avoidance_manoeuvres = 0;
  double best_view_similarity_mean = 0.0;
  double best_view_similarity_std = 0.0;
  double path_similarity_mean = 0.0;
  double path_similarity_std = 0.0;
  double length_mean_m = 0.0;
  double length_std_m = 0.0;
  double length_cv = 0.0;            // std / mean
  double length_slope_m_per_week = 0.0;
  double length_slope_ci95_m_per_week = 0.0;  // half-width
  bool length_trend_flat = true;
  double bending_energy_mean = 0.0;
  double bending_energy_std = 0.0;
  double lateral_mean_m = 0.0;
  double lateral_max_m = 0.0;        // the largest of the runs
  double duration_mean_s = 0.0;
};

struct EpisodicSummary {
  Ticks counted_from = 0;            // runs starting at or after this (day 8) are counted
  RobotSummary static_robot, adaptive_robot;
  double best_view_ratio = 0.0;      // adaptive / static best-view similarity
  double path_ratio = 0.0;           // adaptive / static path similarity
};

EpisodicSummary Summarise(const EpisodicResult& result, Ticks week_one_end);

// Mean and sample standard deviation (0 for fewer than 2 values).
struct MeanStd {
  double mean = 0.0;
  double std = 0.0;
};
MeanStd MeanAndStd(const std::vector<double>& values);

}  // namespace evermap::eval
