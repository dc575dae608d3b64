// The PNG plots of the episodic report (episodic_report.h), drawn by the
// export module (plot.h, world_export.h).
#include "episodic_plots.h"

#include <cmath>
#include <filesystem>

#include "evermap/eval/episodic_summary.h"
#include "evermap/export/plot.h"
#include "evermap/export/world_export.h"

namespace evermap::eval::detail {
namespace {

using exporting::PlotOptions;
using exporting::PlotSeries;

constexpr std::array<uint8_t, 3> kStaticRgb = {214, 39, 40};
constexpr std::array<uint8_t, 3> kAdaptiveRgb = {31, 119, 180};

std::array<uint8_t, 3> RobotRgb(Robot r) { return r == Robot::kStatic ? kStaticRgb : kAdaptiveRgb; }

// Lighter shade of a colour, for secondary series.
std::array<uint8_t, 3> Light(std::array<uint8_t, 3> c) {
  for (uint8_t& v : c) v = static_cast<uint8_t>(v + (255 - v) / 2);
  return c;
}

// The days (since the teach day) the parcel was there at a run, as bands.
std::vector<exporting::PlotBand> ParcelBands(const EpisodicResult& result, const sim::World& world,
                                             const std::string& object) {
  std::vector<exporting::PlotBand> bands;
  for (const EpisodicRun& r : result.runs) {
    if (r.robot != Robot::kStatic || !world.IsPresent(object, r.start)) continue;
    const double run = r.index + 1;
    if (!bands.empty() && bands.back().x_to >= run - 1.0) {
      bands.back().x_to = run + 0.5;
    } else {
      bands.push_back({run - 0.5, run + 0.5, bands.empty() ? "parcel in the office" : "", {255, 230, 200}});
    }
  }
  return bands;
}

std::string File(const std::string& dir, const std::string& name) {
  return (std::filesystem::path(dir) / name).string();
}

}  // namespace

void WriteSimilarityPlot(const EpisodicResult& result, const sim::World& world, const std::string& object,
                         const std::string& dir) {
  std::vector<PlotSeries> series;
  for (Robot robot : {Robot::kStatic, Robot::kAdaptive}) {
    PlotSeries best, path;
    best.label = std::string(RobotName(robot)) + ": best view per node (mean +- std)";
    path.label = std::string(RobotName(robot)) + ": along the path";
    best.rgb = RobotRgb(robot);
    path.rgb = Light(RobotRgb(robot));
    path.style = PlotSeries::Style::kLine;
    for (const EpisodicRun& r : result.runs) {
      if (r.robot != robot) continue;
      std::vector<double> per_node;
      for (const navigation::NodeScore& n : r.run.metrics.nodes) per_node.push_back(n.best_similarity);
      const MeanStd m = MeanAndStd(per_node);
      best.x.push_back(r.index + 1);
      best.y.push_back(m.mean);
      best.y_error.push_back(m.std);
      path.x.push_back(r.index + 1);
      path.y.push_back(r.run.metrics.path_similarity_mean);
    }
    series.push_back(best);
    series.push_back(path);
  }
  PlotOptions o;
  o.title = "Similarity of the day's views to the map's reference views (Dayoub et al. Fig. 8)";
  o.x_label = "run";
  o.y_label = "verified matches";
  o.bands = ParcelBands(result, world, object);
  exporting::WritePlotPng(File(dir, "similarity.png"), series, o);
}

void WriteLengthPlot(const EpisodicResult& result, const sim::World& world, const std::string& object,
                     const std::string& dir) {
  std::vector<exporting::PlotPanel> panels(2);
  for (Robot robot : {Robot::kStatic, Robot::kAdaptive}) {
    PlotSeries length, bending;
    length.label = bending.label = RobotName(robot);
    length.rgb = bending.rgb = RobotRgb(robot);
    for (const EpisodicRun& r : result.runs) {
      if (r.robot != robot) continue;
      const bool ok = r.run.outcome == navigation::RunOutcome::kArrived;
      length.x.push_back(r.index + 1);
      length.y.push_back(ok ? r.run.metrics.length_m : NAN);
      bending.x.push_back(r.index + 1);
      bending.y.push_back(ok ? r.run.metrics.bending_energy : NAN);
    }
    panels[0].series.push_back(length);
    panels[1].series.push_back(bending);
  }
  panels[0].options.title = "Trajectory length per run (Fig. 9; runs that did not arrive left out)";
  panels[0].options.x_label = "run";
  panels[0].options.y_label = "L [m]";
  panels[1].options.title = "Bending energy per run (eq. 7, 5 cm arc-length resampling)";
  panels[1].options.x_label = "run";
  panels[1].options.y_label = "B_E [1/m^2]";
  for (auto& p : panels) p.options.bands = ParcelBands(result, world, object);
  exporting::WritePlotGridPng(File(dir, "length.png"), panels, 1);
}

void WriteMemoryPlot(const EpisodicResult& result, const std::string& dir) {
  std::vector<exporting::PlotPanel> panels;
  for (const auto& [id, node] : result.taught.nodes) {
    exporting::PlotPanel panel;
    PlotSeries ltm, stm;
    ltm.label = "LTM";
    stm.label = "STM";
    ltm.rgb = {44, 160, 44};
    stm.rgb = {255, 127, 14};
    ltm.thickness = stm.thickness = 1;
    for (const EpisodicRun& r : result.runs) {
      if (r.robot != Robot::kAdaptive) continue;
      for (const NodeMemory& m : r.memory) {
        if (m.node != id) continue;
        ltm.x.push_back(r.index + 1);
        ltm.y.push_back(m.ltm);
        stm.x.push_back(r.index + 1);
        stm.y.push_back(m.stm);
      }
    }
    panel.series = {ltm, stm};
    panel.options.title = "node " + std::to_string(id);
    panel.options.x_label = "run (adaptive map before the night's update)";
    panel.options.y_label = "features";
    panel.options.width = 440;
    panel.options.height = 260;
    panels.push_back(std::move(panel));
  }
  exporting::WritePlotGridPng(File(dir, "memory.png"), panels, 2);
}

bool WriteTrajectoryPlots(const EpisodicResult& result, const sim::World& world, const std::string& object,
                          const std::string& dir) {
  // A colour per week, from blue (first) to red (last).
  int last_week = 0;
  for (const EpisodicRun& r : result.runs) {
    last_week = std::max(last_week, static_cast<int>(TicksToSeconds(r.start - result.teach_time) / (7 * 86400.0)));
  }
  auto week_rgb = [&](int week) -> std::array<uint8_t, 3> {
    const double f = last_week > 0 ? static_cast<double>(week) / last_week : 0.0;
    return {static_cast<uint8_t>(40 + 200 * f), static_cast<uint8_t>(90 + 40 * (1 - std::abs(2 * f - 1))),
            static_cast<uint8_t>(230 - 200 * f)};
  };
  auto path_of = [](const EpisodicRun& r) {
    exporting::PlanPath p;
    for (const DrivenSample& d : r.run.trajectory) p.points.emplace_back(d.truth.x(), d.truth.y());
    p.thickness = 1;
    p.mark_end = false;
    return p;
  };
  exporting::PlanPath taught;
  for (const Pose2D& p : result.taught_path.poses) taught.points.emplace_back(p.x, p.y);
  taught.rgb = {120, 120, 120};
  taught.thickness = 4;
  taught.label = "taught path (true)";
  taught.mark_end = false;

  std::vector<exporting::PlanPath> all = {taught};
  std::vector<bool> week_labelled(last_week + 1, false);
  for (const EpisodicRun& r : result.runs) {
    exporting::PlanPath p = path_of(r);
    const int week = static_cast<int>(TicksToSeconds(r.start - result.teach_time) / (7 * 86400.0));
    p.rgb = week_rgb(week);
    if (!week_labelled[week]) {
      p.label = "week " + std::to_string(week + 1);
      week_labelled[week] = true;
    }
    all.push_back(std::move(p));
  }
  const Ticks plan_time = result.runs.empty() ? result.teach_time : result.runs.front().start;
  exporting::WritePathsPng(world, world.SceneAt(plan_time), all, File(dir, "trajectories.png"),
                           "every run of both robots (true trajectories), coloured by week");

  std::vector<exporting::PlanPath> parcel = {taught};
  Ticks parcel_time = 0;
  for (const EpisodicRun& r : result.runs) {
    if (!world.IsPresent(object, r.start)) continue;
    if (parcel_time == 0) parcel_time = r.start;
    exporting::PlanPath p = path_of(r);
    p.rgb = RobotRgb(r.robot);
    p.thickness = 2;
    if (parcel.size() <= 2) p.label = std::string(RobotName(r.robot)) + " robot";
    parcel.push_back(std::move(p));
  }
  if (parcel_time == 0) return false;
  exporting::WritePathsPng(world, world.SceneAt(parcel_time), parcel, File(dir, "parcel.png"),
                           "the runs while the parcel was in the office (scene of the first such run)");
  return true;
}

}  // namespace evermap::eval::detail
