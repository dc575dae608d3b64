// What `evermap navigate` and `evermap heading` print and write: the run's
// trajectory CSV, the paths for the plan PNG, the run as JSON and as text,
// and the open-loop heading per panorama.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evermap/eval/sim_navigation.h"
#include "evermap/export/world_export.h"
#include "evermap/navigation/route_guide.h"

namespace evermap::app {

// time_s,x,y,yaw_deg (true),odo_x,odo_y,odo_yaw_deg,avoiding
std::string TrajectoryCsv(const eval::SimNavigationRun& run);
// The taught true path (grey), the driven true path (red) and the odometry (blue).
std::vector<exporting::PlanPath> RunPlanPaths(const eval::SimNavigationRun& run, const eval::TaughtPath& taught);
nlohmann::json RunJson(const eval::SimNavigationRun& run, const eval::SimNavigationRequest& request,
                       const sim::World& world, const map::HybridMap& map, const std::string& map_path, const std::string& taught_path);
std::string RunText(const eval::SimNavigationRun& run, const eval::SimNavigationRequest& request);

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
