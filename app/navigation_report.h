// What `evermap navigate` and `evermap heading` print and write: the run's
// trajectory CSV, the paths for the plan PNG, the run as JSON and as text,
// the same for a live run (`navigate --live`: no ground truth, the robot's
// odometry and the control loop's timing instead), and the open-loop
// heading per panorama.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evermap/eval/sim_navigation.h"
#include "evermap/export/world_export.h"
#include "evermap/navigation/live_navigation.h"
#include "evermap/navigation/route_guide.h"

namespace evermap::app {

// time_s,x,y,yaw_deg (true),odo_x,odo_y,odo_yaw_deg,avoiding
std::string TrajectoryCsv(const eval::SimNavigationRun& run);
// The taught true path (grey), the driven true path (red) and the odometry (blue).
std::vector<exporting::PlanPath> RunPlanPaths(const eval::SimNavigationRun& run, const eval::TaughtPath& taught);
nlohmann::json RunJson(const eval::SimNavigationRun& run, const eval::SimNavigationRequest& request,
                       const sim::World& world, const map::HybridMap& map, const std::string& map_path, const std::string& taught_path);
std::string RunText(const eval::SimNavigationRun& run, const eval::SimNavigationRequest& request);

// What a live run was (for its JSON and text).
struct LiveRunInfo {
  std::string map_path;
  std::string live_ini;
  std::string robot_plugin;
  std::string robot_ini;
  std::string robot_section;
  std::string recording;       // the rawlog of the sensors
  navigation::Route route;
  map::ViewMode mode = map::ViewMode::kAdaptive;
  std::string strategy;
  double control_period_s = 0.1;
  uint64_t panoramas_received = 0;
  uint64_t panoramas_unreadable = 0;  // external images that could not be loaded
};
// wall_s,time_s,odo_x,odo_y,odo_yaw_deg,speed_mps,state,nodes_reached,avoiding,stale,step_ms
std::string LiveTrajectoryCsv(const navigation::LiveNavigationRun& run);
nlohmann::json LiveRunJson(const navigation::LiveNavigationRun& run, const LiveRunInfo& info);
std::string LiveRunText(const navigation::LiveNavigationRun& run, const LiveRunInfo& info);
// One progress line for a step that processed a panorama:
// "  12.3 s  following 2->3  nodes 3/5  yaw 10.2 deg  desired 12.5 deg  speed 0.28 m/s  lag 140 ms"
std::string LiveStepLine(const navigation::LiveStep& step, const navigation::Route& route);

// stamp,state,leg,k,j,s_k,s_j,theta_k_deg,theta_j_deg,heading_status,w_k,theta_r_deg,correction_deg,
// desired_deg,desired_odom_deg,travelled_m,advanced
std::string HeadingCsv(const std::vector<navigation::GuideSample>& samples, const navigation::Route& route);
// `odometry`: the run's odometry positions at the guided panoramas, scored
// as a real robot can score itself (length, bending energy; no ground truth).
nlohmann::json HeadingJson(const std::vector<navigation::GuideSample>& samples, const navigation::RouteGuide& guide,
                           const std::vector<navigation::Point2>& odometry, const std::string& map_path,
                           const std::string& rawlog_path, map::ViewMode mode);
std::string HeadingText(const std::vector<navigation::GuideSample>& samples, const navigation::RouteGuide& guide,
                        const std::vector<navigation::Point2>& odometry, size_t panoramas);

}  // namespace evermap::app
