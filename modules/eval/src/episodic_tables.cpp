// runs.csv and summary.json of the episodic report (episodic_report.h).
#include <nlohmann/json.hpp>

#include "evermap/core/text.h"
#include "evermap/eval/episodic_report.h"

namespace evermap::eval {
namespace {

std::string F(double v, int decimals) { return FormatFixed(v, decimals); }

nlohmann::json RobotJson(const RobotSummary& s) {
  return {{"runs", s.runs},
          {"runs_all", s.runs_all},
          {"runs_reached_goal", s.runs_reached_goal},
          {"failed_runs_all", s.failed},
          {"collisions", s.collisions},
          {"avoidance_manoeuvres", s.avoidance_manoeuvres},
          {"best_view_similarity_mean", s.best_view_similarity_mean},
          {"best_view_similarity_std", s.best_view_similarity_std},
          {"path_similarity_mean", s.path_similarity_mean},
          {"path_similarity_std", s.path_similarity_std},
          {"length_mean_m", s.length_mean_m},
          {"length_std_m", s.length_std_m},
          {"length_cv", s.length_cv},
          {"length_slope_m_per_week", s.length_slope_m_per_week},
          {"length_slope_ci95_m_per_week", s.length_slope_ci95_m_per_week},
          {"length_trend_flat", s.length_trend_flat},
          {"bending_energy_mean", s.bending_energy_mean},
          {"bending_energy_std", s.bending_energy_std},
          {"lateral_mean_m", s.lateral_mean_m},
          {"lateral_max_m", s.lateral_max_m},
          {"duration_mean_s", s.duration_mean_s}};
}

}  // namespace

std::string RunsCsv(const EpisodicResult& result, const sim::World& world, const ReportContext& context) {
  std::string csv =
      "run,robot,start_utc,day,weekday,parcel,outcome,reason,reached_goal,goal_distance_m,length_m,"
      "bending_energy,lateral_mean_m,lateral_max_m,duration_s,collisions,avoidance_manoeuvres,nodes_reached,"
      "path_similarity_mean,best_similarity_mean";
  for (map::NodeId id : result.route.nodes) csv += ",s_best_" + std::to_string(id);
  for (const auto& [id, node] : result.taught.nodes) csv += ",ltm_" + std::to_string(id) + ",stm_" + std::to_string(id);
  csv += "\n";
  static const char* kDays[] = {"Mon", "Tue", "Wed", "Thu", "Fri", "Sat", "Sun"};
  for (const EpisodicRun& r : result.runs) {
    const SimNavigationRun& run = r.run;
    double best_sum = 0.0;
    for (const navigation::NodeScore& n : run.metrics.nodes) best_sum += n.best_similarity;
    const double best_mean = run.metrics.nodes.empty() ? 0.0 : best_sum / run.metrics.nodes.size();
    std::string reason = r.failure();
    for (char& c : reason) {
      if (c == ',' || c == '"' || c == '\n') c = ';';
    }
    csv += std::to_string(r.index + 1) + "," + RobotName(r.robot) + "," + FormatIsoUtc(r.start) + "," +
           std::to_string(world.DayNumber(r.start)) + "," + kDays[world.Weekday(r.start)] + "," +
           (world.IsPresent(context.parcel_object, r.start) ? "1" : "0") + "," +
           navigation::RunOutcomeName(run.outcome) + "," + reason + "," + (run.reached_goal ? "1" : "0") + "," +
           F(run.goal_distance_m, 3) + "," + F(run.metrics.length_m, 3) + "," + F(run.metrics.bending_energy, 4) +
           "," + F(run.metrics.lateral_mean_m, 4) + "," + F(run.metrics.lateral_max_m, 4) + "," +
           F(run.metrics.duration_s, 2) + "," + std::to_string(run.metrics.collisions) + "," +
           std::to_string(run.metrics.avoidance_manoeuvres) + "," + std::to_string(run.metrics.nodes_reached) + "," +
           F(run.metrics.path_similarity_mean, 2) + "," + F(best_mean, 2);
    for (const navigation::NodeScore& n : run.metrics.nodes) csv += "," + std::to_string(n.best_similarity);
    for (const NodeMemory& m : r.memory) csv += "," + std::to_string(m.ltm) + "," + std::to_string(m.stm);
    csv += "\n";
  }
  return csv;
}

std::string SummaryJson(const EpisodicResult& result, const EpisodicSummary& summary, const ReportContext& context) {
  const PaperFigures paper;
  nlohmann::json j = {
      {"format", "evermap episodic experiment"},
      {"version", 1},
      {"command", context.command},
      {"world", context.world_name},
      {"teach_utc", FormatIsoUtc(result.teach_time)},
      {"route", navigation::RouteText(result.route)},
      {"runs_per_robot", result.runs.size() / 2},
      {"counted_from_utc", FormatIsoUtc(summary.counted_from)},
      {"views_per_node", context.views_per_node},
      {"robots", {{"static", RobotJson(summary.static_robot)}, {"adaptive", RobotJson(summary.adaptive_robot)}}},
      {"best_view_ratio", summary.best_view_ratio},
      {"path_ratio", summary.path_ratio},
      {"paper",
       {{"static_similarity_mean", paper.static_similarity_mean},
        {"static_similarity_std", paper.static_similarity_std},
        {"adaptive_similarity_mean", paper.adaptive_similarity_mean},
        {"adaptive_similarity_std", paper.adaptive_similarity_std},
        {"ratio", paper.adaptive_similarity_mean / paper.static_similarity_mean},
        {"length_mean_m", paper.length_mean_m},
        {"length_std_m", paper.length_std_m}}},
      {"wall_s", result.wall_s}};
  return j.dump(2) + "\n";
}

}  // namespace evermap::eval
