#include "navigation_report.h"

#include <cstdio>

#include "evermap/core/text.h"
#include "evermap/navigation/run_metrics.h"
#include "evermap/core/time.h"
#include "evermap/vision/angles.h"

namespace evermap::app {
namespace {

// The heading's status while following; otherwise the guide's state (the
// panorama that arrived carries no new heading).
const char* StatusOf(const navigation::GuideSample& s) {
  return s.state == navigation::GuideState::kFollowing ? navigation::HeadingStatusName(s.heading.status)
                                                       : navigation::GuideStateName(s.state);
}

std::string Deg(const std::optional<double>& rad, int decimals = 2) {
  return rad ? FormatFixed(vision::RadToDeg(*rad), decimals) : std::string();
}

nlohmann::json OrNull(const std::optional<double>& rad) {
  return rad ? nlohmann::json(vision::RadToDeg(*rad)) : nlohmann::json();
}

nlohmann::json MeasurementJson(const std::optional<navigation::NodeMeasurement>& m) {
  if (!m) return nlohmann::json();
  return {{"node", m->node},
          {"similarity", m->similarity},
          {"status", std::string(vision::PoseStatusName(m->status))},
          {"theta_deg", OrNull(m->theta_rad)},
          {"to_centre_deg", OrNull(m->to_centre_rad)},
          {"passed", m->passed ? nlohmann::json(*m->passed) : nlohmann::json()}};
}

nlohmann::json NodesJson(const std::vector<navigation::NodeScore>& scores) {
  nlohmann::json nodes = nlohmann::json::array();
  for (const navigation::NodeScore& n : scores) {
    nodes.push_back({{"node", n.node},
                     {"reached", n.reached},
                     {"similarity", n.best_similarity},
                     {"mean_similarity", n.mean_similarity},
                     {"panoramas", n.panoramas}});
  }
  return nodes;
}

nlohmann::json SampleJson(const navigation::GuideSample& s) {
  nlohmann::json j = {{"stamp", FormatIsoUtc(s.stamp)},
                      {"state", navigation::GuideStateName(s.state)},
                      {"leg", s.leg},
                      {"advanced", s.advanced},
                      {"travelled_m", s.travelled_m}};
  if (s.localised_node) {
    j["localised_node"] = *s.localised_node;
    j["localised_similarity"] = s.localised_similarity;
  }
  if (s.current) {
    j["k"] = MeasurementJson(s.current);
    j["j"] = MeasurementJson(s.next);
    j["heading_status"] = StatusOf(s);
    j["weight_k"] = s.heading.weight_current;
    j["theta_r_deg"] = vision::RadToDeg(s.heading.theta_rad);
    j["correction_deg"] = vision::RadToDeg(s.correction_rad);
    j["desired_deg"] = vision::RadToDeg(s.desired_rad);
  }
  if (!s.reason.empty()) j["reason"] = s.reason;
  return j;
}

}  // namespace

std::string TrajectoryCsv(const eval::SimNavigationRun& run) {
  std::string csv = "time_s,x,y,yaw_deg,odo_x,odo_y,odo_yaw_deg,avoiding\n";
  for (const eval::DrivenSample& d : run.trajectory) {
    csv += FormatFixed(d.time_s, 2) + "," + FormatFixed(d.truth.x(), 4) + "," + FormatFixed(d.truth.y(), 4) + "," +
           FormatFixed(vision::RadToDeg(d.truth.z()), 2) + "," + FormatFixed(d.odometry.x, 4) + "," +
           FormatFixed(d.odometry.y, 4) + "," + FormatFixed(vision::RadToDeg(d.odometry.yaw), 2) + "," +
           (d.avoiding ? "1" : "0") + "\n";
  }
  return csv;
}

std::vector<exporting::PlanPath> RunPlanPaths(const eval::SimNavigationRun& run, const eval::TaughtPath& taught) {
  exporting::PlanPath teach, driven, odometry;
  for (const Pose2D& p : taught.poses) teach.points.emplace_back(p.x, p.y);
  teach.rgb = {120, 120, 120};
  teach.thickness = 4;
  teach.label = "taught path (true)";
  teach.mark_end = false;
  for (const eval::DrivenSample& d : run.trajectory) {
    driven.points.emplace_back(d.truth.x(), d.truth.y());
    odometry.points.emplace_back(d.odometry.x, d.odometry.y);
  }
  driven.rgb = {220, 30, 30};
  driven.label = "driven (true)";
  odometry.rgb = {40, 90, 220};
  odometry.thickness = 1;
  odometry.label = "driven (odometry)";
  return {teach, odometry, driven};
}

nlohmann::json RunJson(const eval::SimNavigationRun& run, const eval::SimNavigationRequest& request,
                       const sim::World& world, const map::HybridMap& map, const std::string& map_path, const std::string& taught_path) {
  const nlohmann::json nodes = NodesJson(run.metrics.nodes);
  nlohmann::json collisions = nlohmann::json::array();
  for (const sim::Collision& c : run.collisions) {
    collisions.push_back(
        {{"time_s", c.time_s}, {"x", c.pose.x()}, {"y", c.pose.y()}, {"object", world.ObjectName(c.object_id)}});
  }
  nlohmann::json samples = nlohmann::json::array();
  for (const navigation::GuideSample& s : run.samples) samples.push_back(SampleJson(s));
  return {{"map", map_path},
          {"map_nodes", map.nodes.size()},
          {"route", navigation::RouteText(request.route)},
          {"mode", map::ViewModeName(request.mode)},
          {"avoid", run.strategy},
          {"start", FormatIsoUtc(request.start)},
          {"start_pose", {request.start_pose.x(), request.start_pose.y(), vision::RadToDeg(request.start_pose.z())}},
          {"seed", request.seed},
          {"taught", taught_path},
          {"scored", "true trajectory against the teach run's true path"},
          {"outcome", navigation::RunOutcomeName(run.outcome)},
          {"reason", run.reason},
          {"reached_goal", run.reached_goal},
          {"goal_distance_m", run.goal_distance_m},
          {"collisions", run.metrics.collisions},
          {"collision_list", collisions},
          {"avoidance_manoeuvres", run.metrics.avoidance_manoeuvres},
          {"length_m", run.metrics.length_m},
          {"bending_energy", run.metrics.bending_energy},
          {"lateral_mean_m", run.metrics.lateral_mean_m},
          {"lateral_max_m", run.metrics.lateral_max_m},
          {"duration_s", run.metrics.duration_s},
          {"nodes_reached", run.metrics.nodes_reached},
          {"path_similarity_mean", run.metrics.path_similarity_mean},
          {"panoramas", run.panoramas},
          {"nodes", nodes},
          {"samples", samples}};
}

std::string RunText(const eval::SimNavigationRun& run, const eval::SimNavigationRequest& request) {
  const navigation::RunMetrics& m = run.metrics;
  char line[512];
  std::string out;
  std::snprintf(line, sizeof(line), "route %s, %s views, %s avoidance: %s%s%s\n",
                navigation::RouteText(request.route).c_str(), std::string(map::ViewModeName(request.mode)).c_str(),
                run.strategy.c_str(), navigation::RunOutcomeName(run.outcome), run.reason.empty() ? "" : " - ",
                run.reason.c_str());
  out += line;
  std::snprintf(line, sizeof(line),
                "  reached goal %s (%.2f m from the last node), %zu/%zu nodes, %.1f s, %d collision(s), "
                "%d avoidance manoeuvre(s)\n",
                run.reached_goal ? "yes" : "no", run.goal_distance_m, m.nodes_reached, request.route.nodes.size(),
                m.duration_s, m.collisions, m.avoidance_manoeuvres);
  out += line;
  std::snprintf(line, sizeof(line),
                "  length %.2f m, bending energy %.4f 1/m^2, lateral deviation mean %.3f m, max %.3f m (true path)\n",
                m.length_m, m.bending_energy, m.lateral_mean_m, m.lateral_max_m);
  out += line;
  out += "  node similarity (best view):";
  for (const navigation::NodeScore& n : m.nodes) out += " " + std::to_string(n.node) + ":" + std::to_string(n.best_similarity);
  out += "\n";
  return out;
}

std::string LiveTrajectoryCsv(const navigation::LiveNavigationRun& run) {
  std::string csv = "wall_s,time_s,odo_x,odo_y,odo_yaw_deg,speed_mps,state,nodes_reached,avoiding,stale,step_ms\n";
  for (const navigation::LiveStep& s : run.steps) {
    csv += FormatFixed(s.wall_s, 3) + "," + FormatFixed(s.time_s, 3) + "," + FormatFixed(s.odometry.x, 4) + "," +
           FormatFixed(s.odometry.y, 4) + "," + FormatFixed(vision::RadToDeg(s.odometry.yaw), 2) + "," +
           FormatFixed(s.speed_mps, 3) + "," + navigation::GuideStateName(s.state) + "," +
           std::to_string(s.nodes_reached) + "," + (s.avoiding ? "1" : "0") + "," + (s.stale ? "1" : "0") + "," +
           FormatFixed(s.step_ms, 1) + "\n";
  }
  return csv;
}

nlohmann::json LiveRunJson(const navigation::LiveNavigationRun& run, const LiveRunInfo& info) {
  std::vector<navigation::GuideSample> guide_samples;
  std::vector<navigation::Point2> odometry;
  nlohmann::json samples = nlohmann::json::array();
  for (const navigation::LiveStep& s : run.steps) {
    if (!s.sample) continue;
    odometry.push_back({s.odometry.x, s.odometry.y});  // at the guided panoramas, as `heading` scores
    guide_samples.push_back(*s.sample);
    nlohmann::json j = SampleJson(*s.sample);
    j["wall_s"] = s.wall_s;
    if (s.lag_ms) j["lag_ms"] = *s.lag_ms;
    samples.push_back(std::move(j));
  }
  const navigation::LoopTiming& t = run.timing;
  return {{"map", info.map_path},
          {"live", info.live_ini},
          {"robot_plugin", info.robot_plugin},
          {"robot_ini", info.robot_ini},
          {"robot_section", info.robot_section},
          {"recording", info.recording},
          {"route", navigation::RouteText(info.route)},
          {"mode", map::ViewModeName(info.mode)},
          {"avoid", info.strategy},
          {"scored", "the robot's odometry (no ground truth)"},
          {"outcome", navigation::LiveOutcomeName(run.outcome)},
          {"reason", run.reason},
          {"arrived", run.outcome == navigation::LiveOutcome::kArrived},
          {"nodes_reached", run.nodes_reached},
          {"avoidance_manoeuvres", run.manoeuvres},
          {"length_m", run.length_m},
          {"bending_energy", navigation::BendingEnergy(odometry)},
          {"duration_s", run.duration_s},
          {"panoramas_received", info.panoramas_received},
          {"panoramas_unreadable", info.panoramas_unreadable},
          {"panoramas_used", run.panoramas_used},
          {"lag_mean_ms", run.mean_lag_ms},
          {"lag_max_ms", run.max_lag_ms},
          {"control",
           {{"period_s", info.control_period_s},
            {"steps", t.steps},
            {"mean_period_s", t.mean_period_s},
            {"max_period_s", t.max_period_s},
            {"rate_hz", t.mean_period_s > 0 ? 1.0 / t.mean_period_s : 0.0},
            {"overruns", t.overruns},
            {"stale_steps", t.stale_steps},
            {"mean_step_ms", t.mean_step_ms},
            {"max_step_ms", t.max_step_ms}}},
          {"nodes", NodesJson(navigation::ScoreNodes(info.route, guide_samples, run.nodes_reached))},
          {"samples", samples}};
}

std::string LiveRunText(const navigation::LiveNavigationRun& run, const LiveRunInfo& info) {
  const navigation::LoopTiming& t = run.timing;
  char line[512];
  std::string out;
  std::snprintf(line, sizeof(line), "route %s, %s views, %s avoidance, live: %s%s%s\n",
                navigation::RouteText(info.route).c_str(), std::string(map::ViewModeName(info.mode)).c_str(),
                info.strategy.c_str(), navigation::LiveOutcomeName(run.outcome), run.reason.empty() ? "" : " - ",
                run.reason.c_str());
  out += line;
  std::snprintf(line, sizeof(line),
                "  %zu/%zu nodes, %.1f s, %.2f m by odometry, %d avoidance manoeuvre(s), %llu/%llu panoramas used, "
                "lag mean %.0f ms, max %.0f ms\n",
                run.nodes_reached, info.route.nodes.size(), run.duration_s, run.length_m, run.manoeuvres,
                static_cast<unsigned long long>(run.panoramas_used),
                static_cast<unsigned long long>(info.panoramas_received), run.mean_lag_ms, run.max_lag_ms);
  out += line;
  std::snprintf(line, sizeof(line),
                "  control loop: %llu steps at %.1f Hz (period %.3f s, max %.3f s; target %.3f s), step mean %.1f ms, "
                "max %.1f ms, %llu overrun(s), %llu stale step(s)\n",
                static_cast<unsigned long long>(t.steps), t.mean_period_s > 0 ? 1.0 / t.mean_period_s : 0.0,
                t.mean_period_s, t.max_period_s, info.control_period_s, t.mean_step_ms, t.max_step_ms,
                static_cast<unsigned long long>(t.overruns), static_cast<unsigned long long>(t.stale_steps));
  out += line;
  if (info.panoramas_unreadable > 0) {
    out += "  " + std::to_string(info.panoramas_unreadable) + " panorama(s) could not be loaded (skipped)\n";
  }
  return out;
}

std::string LiveStepLine(const navigation::LiveStep& step, const navigation::Route& route) {
  std::string where = navigation::GuideStateName(step.state);
  const navigation::GuideSample* s = step.sample ? &*step.sample : nullptr;
  if (s && s->current && s->leg + 1 < route.nodes.size()) {
    where += " " + std::to_string(route.nodes[s->leg]) + "->" + std::to_string(route.nodes[s->leg + 1]);
  }
  std::string out = "  " + FormatFixed(step.wall_s, 1) + " s  " + where + "  nodes " +
                    std::to_string(step.nodes_reached) + "/" + std::to_string(route.nodes.size()) + "  yaw " +
                    FormatFixed(vision::RadToDeg(step.odometry.yaw), 1) + " deg";
  if (s && s->current) out += "  desired " + FormatFixed(vision::RadToDeg(s->desired_odom_rad), 1) + " deg";
  out += "  speed " + FormatFixed(step.speed_mps, 2) + " m/s";
  if (step.lag_ms) out += "  lag " + FormatFixed(*step.lag_ms, 0) + " ms";
  if (step.avoiding) out += "  avoiding";
  return out;
}

std::string HeadingCsv(const std::vector<navigation::GuideSample>& samples, const navigation::Route& route) {
  std::string csv =
      "stamp,state,leg,k,j,s_k,s_j,theta_k_deg,theta_j_deg,heading_status,w_k,theta_r_deg,correction_deg,"
      "desired_deg,desired_odom_deg,travelled_m,advanced\n";
  for (const navigation::GuideSample& s : samples) {
    csv += FormatIsoUtc(s.stamp) + "," + navigation::GuideStateName(s.state) + "," + std::to_string(s.leg) + ",";
    if (s.current) {
      csv += std::to_string(route.nodes[s.leg]) + "," + std::to_string(route.nodes[s.leg + 1]) + "," +
             std::to_string(s.current->similarity) + "," + std::to_string(s.next->similarity) + "," +
             Deg(s.current->theta_rad) + "," + Deg(s.next->theta_rad) + "," +
             StatusOf(s) + "," + FormatFixed(s.heading.weight_current, 3) + "," +
             FormatFixed(vision::RadToDeg(s.heading.theta_rad), 2) + "," +
             FormatFixed(vision::RadToDeg(s.correction_rad), 2) + "," + FormatFixed(vision::RadToDeg(s.desired_rad), 2) +
             "," + FormatFixed(vision::RadToDeg(s.desired_odom_rad), 2);
    } else {
      csv += ",,,,,,,,,,,";
    }
    csv += "," + FormatFixed(s.travelled_m, 3) + "," + (s.advanced ? "1" : "0") + "\n";
  }
  return csv;
}

nlohmann::json HeadingJson(const std::vector<navigation::GuideSample>& samples, const navigation::RouteGuide& guide,
                           const std::vector<navigation::Point2>& odometry, const std::string& map_path,
                           const std::string& rawlog_path, map::ViewMode mode) {
  nlohmann::json rows = nlohmann::json::array();
  for (const navigation::GuideSample& s : samples) rows.push_back(SampleJson(s));
  const nlohmann::json nodes = NodesJson(navigation::ScoreNodes(guide.route(), samples, guide.nodes_reached()));
  return {{"map", map_path},
          {"scored", "odometry at the guided panoramas"},
          {"length_m", navigation::TrajectoryLength(odometry)},
          {"bending_energy", navigation::BendingEnergy(odometry)},
          {"nodes", nodes},
          {"rawlog", rawlog_path},
          {"route", navigation::RouteText(guide.route())},
          {"mode", map::ViewModeName(mode)},
          {"state", navigation::GuideStateName(guide.state())},
          {"nodes_reached", guide.nodes_reached()},
          {"samples", rows}};
}

std::string HeadingText(const std::vector<navigation::GuideSample>& samples, const navigation::RouteGuide& guide,
                        const std::vector<navigation::Point2>& odometry, size_t panoramas) {
  std::string out = "time                      leg   k   j   S_k   S_j  theta_k  theta_j  theta_r  corr  status\n";
  char line[256];
  const navigation::Route& route = guide.route();
  for (const navigation::GuideSample& s : samples) {
    if (!s.current) {
      std::snprintf(line, sizeof(line), "%s  %s\n", FormatIsoUtc(s.stamp).c_str(), navigation::GuideStateName(s.state));
    } else {
      std::snprintf(line, sizeof(line), "%s  %3zu %3u %3u %5u %5u %8s %8s %8.1f %5.1f  %s%s\n",
                    FormatIsoUtc(s.stamp).c_str(), s.leg, route.nodes[s.leg], route.nodes[s.leg + 1],
                    s.current->similarity, s.next->similarity, Deg(s.current->theta_rad, 1).c_str(),
                    Deg(s.next->theta_rad, 1).c_str(), vision::RadToDeg(s.heading.theta_rad),
                    vision::RadToDeg(s.correction_rad), StatusOf(s),
                    s.advanced ? " (passed a node)" : "");
    }
    out += line;
  }
  std::snprintf(line, sizeof(line), "%zu of %zu panoramas guided; route %s: %s, %zu/%zu nodes reached\n",
                samples.size(), panoramas, navigation::RouteText(route).c_str(), navigation::GuideStateName(guide.state()),
                guide.nodes_reached(), route.nodes.size());
  out += line;
  std::snprintf(line, sizeof(line), "odometry over the guided panoramas: length %.2f m, bending energy %.4f 1/m^2\n",
                navigation::TrajectoryLength(odometry), navigation::BendingEnergy(odometry));
  out += line;
  return out;
}

}  // namespace evermap::app
