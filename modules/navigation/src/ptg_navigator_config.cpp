#include "ptg_navigator_config.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>
#include <vector>

#include <mrpt/maps/CPointCloudFilterByDistance.h>
#include <mrpt/nav/holonomic/CAbstractHolonomicReactiveMethod.h>
#include <mrpt/nav/reactive/CReactiveNavigationSystem.h>

#include "evermap/core/options.h"
#include "robot_link.h"

namespace evermap::navigation {
namespace {

// Keys of the MRPT sections that [navigation_ptg] sets.
struct OwnedKey {
  const char* section;
  const char* key;
  const char* owner;  // the [navigation_ptg] key that sets it
};
constexpr OwnedKey kOwnedKeys[] = {
    {"CAbstractPTGBasedReactive", "holonomic_method", "holonomic_method"},
    {"CReactiveNavigationSystem", "RobotModel_shape2D_xs", "robot_radius_m and robot_shape_vertices"},
    {"CReactiveNavigationSystem", "RobotModel_shape2D_ys", "robot_radius_m and robot_shape_vertices"},
    {"CReactiveNavigationSystem", "RobotModel_circular_shape_radius", "robot_radius_m"},
};

// MRPT's message without location and stack trace: the text after
// "Message:" (MRPT 2.5's exception format), else the first non-empty line.
std::string MrptMessage(const std::exception& e) {
  std::istringstream in(e.what());
  std::string line, first;
  while (std::getline(in, line)) {
    const auto b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos) continue;
    line = line.substr(b);
    if (line.rfind("Message:", 0) == 0) {
      const auto m = line.find_first_not_of(" \t", 8);
      return m == std::string::npos ? line : line.substr(m);
    }
    if (first.empty() && line.rfind("====", 0) != 0) first = line;
  }
  return first.empty() ? std::string("(no message)") : first;
}

std::string Trimmed(std::string s) {
  const auto cut = s.find("//");
  if (cut != std::string::npos) s.resize(cut);
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// A scalar key's kind from the value MRPT saves for it: a number, a bool,
// or anything else (text, lists), which MRPT parses itself.
enum class Kind { kNumber, kBool, kOther };
Kind KindOf(const std::string& saved) {
  double d = 0.0;
  if (!config::ParseDouble(saved, d)) return Kind::kNumber;
  if (saved == "true" || saved == "false") return Kind::kBool;
  return Kind::kOther;
}

}  // namespace

const char* HolonomicMethodName(HolonomicMethod method) {
  switch (method) {
    case HolonomicMethod::kND: return "CHolonomicND";
    case HolonomicMethod::kVFF: return "CHolonomicVFF";
    case HolonomicMethod::kFullEval: break;
  }
  return "CHolonomicFullEval";
}

const std::vector<std::string>& PtgAvoidanceOptions::MrptSectionNames() {
  static const std::vector<std::string> names = {
      "CAbstractNavigator",         "CWaypointsNavigator",
      "CAbstractPTGBasedReactive",  "CReactiveNavigationSystem",
      "CPointCloudFilterByDistance", "CHolonomicND",
      "CHolonomicFullEval",         "CHolonomicVFF",
      "CMultiObjectiveMotionOptimizerBase", "CMultiObjMotionOpt_Scalarization",
  };
  return names;
}

// A working configuration for the simulated Pioneer (radius 0.26 m, 0.5 m/s,
// 1 rad/s, sonar to 5 m), after MRPT's reactive2d_config.ini: three
// diff-drive PTGs (circular arcs forwards, the "alpha" family, arcs
// backwards at half priority) over the sonar's 5 m, the multi-objective scalarisation.
MrptSections PtgAvoidanceOptions::DefaultMrptSections() {
  MrptSections s;
  s["CAbstractNavigator"] = {
      {"dist_to_target_for_sending_event", "0"},
      {"alarm_seems_not_approaching_target_timeout", "30"},
      {"dist_check_target_is_blocked", "0.6"},
      {"hysteresis_check_target_is_blocked", "3"},
      {"enable_time_profiler", "false"},
  };
  s["CWaypointsNavigator"] = {
      {"max_distance_to_allow_skip_waypoint", "-1"},
      {"min_timesteps_confirm_skip_waypoints", "1"},
      {"waypoint_angle_tolerance", "5"},
      {"multitarget_look_ahead", "0"},
  };
  s["CAbstractPTGBasedReactive"] = {
      {"robotMax_V_mps", "0.5"},
      {"robotMax_W_degps", "57"},
      {"robotMinCurvRadius", "-1"},
      {"motion_decider_method", "CMultiObjMotionOpt_Scalarization"},
      {"ref_distance", "5.0"},
      {"speedfilter_tau", "0"},
      {"secure_distance_start", "0.05"},
      {"secure_distance_end", "0.15"},
      {"use_delays_model", "false"},
      {"max_distance_predicted_actual_path", "0.15"},
      {"min_normalized_free_space_for_ptg_continuation", "0.2"},
      {"enable_obstacle_filtering", "false"},
      {"evaluate_clearance", "false"},
      {"max_dist_for_timebased_path_prediction", "2.0"},
  };
  s["CReactiveNavigationSystem"] = {
      {"min_obstacles_height", "0"},
      {"max_obstacles_height", "10"},
      {"PTG_COUNT", "3"},
      {"PTG0_Type", "CPTG_DiffDrive_C"},
      {"PTG0_resolution", "0.05"},
      {"PTG0_refDistance", "5.0"},
      {"PTG0_num_paths", "121"},
      {"PTG0_v_max_mps", "0.5"},
      {"PTG0_w_max_dps", "57"},
      {"PTG0_K", "1.0"},
      {"PTG0_score_priority", "1.0"},
      {"PTG1_Type", "CPTG_DiffDrive_alpha"},
      {"PTG1_resolution", "0.05"},
      {"PTG1_refDistance", "5.0"},
      {"PTG1_num_paths", "121"},
      {"PTG1_v_max_mps", "0.5"},
      {"PTG1_w_max_dps", "57"},
      {"PTG1_cte_a0v_deg", "57"},
      {"PTG1_cte_a0w_deg", "57"},
      {"PTG1_score_priority", "1.0"},
      {"PTG2_Type", "CPTG_DiffDrive_C"},
      {"PTG2_resolution", "0.05"},
      {"PTG2_refDistance", "5.0"},
      {"PTG2_num_paths", "121"},
      {"PTG2_v_max_mps", "0.5"},
      {"PTG2_w_max_dps", "57"},
      {"PTG2_K", "-1.0"},
      {"PTG2_score_priority", "0.5"},
  };
  s["CPointCloudFilterByDistance"] = {
      {"min_dist", "0.1"},
      {"angle_tolerance", "5"},
      {"too_old_seconds", "1"},
      {"previous_keyframes", "1"},
      {"max_deletion_ratio", "0.4"},
  };
  s["CHolonomicFullEval"] = {
      {"factorWeights", "0.25 0.1 1 0.05 0.5 1 1"},
      {"factorNormalizeOrNot", "0 0 0 0 1 1 0"},
      {"TOO_CLOSE_OBSTACLE", "0.15"},
      {"TARGET_SLOW_APPROACHING_DISTANCE", "0.1"},
      {"OBSTACLE_SLOW_DOWN_DISTANCE", "0.15"},
      {"HYSTERESIS_SECTOR_COUNT", "5"},
      {"LOG_SCORE_MATRIX", "false"},
      {"clearance_threshold_ratio", "0.1"},
      {"gap_width_ratio_threshold", "0.2"},
      {"PHASE_COUNT", "3"},
      {"PHASE1_FACTORS", "6"},
      {"PHASE1_THRESHOLD", "0.5"},
      {"PHASE2_FACTORS", "4"},
      {"PHASE2_THRESHOLD", "0.7"},
      {"PHASE3_FACTORS", "0 2"},
      {"PHASE3_THRESHOLD", "0.7"},
  };
  s["CHolonomicND"] = {
      {"WIDE_GAP_SIZE_PERCENT", "0.25"},
      {"MAX_SECTOR_DIST_FOR_D2_PERCENT", "0.25"},
      {"RISK_EVALUATION_SECTORS_PERCENT", "0.1"},
      {"RISK_EVALUATION_DISTANCE", "0.4"},
      {"TOO_CLOSE_OBSTACLE", "0.15"},
      {"TARGET_SLOW_APPROACHING_DISTANCE", "0.6"},
      {"factorWeights", "1.0 0.5 2.0 0.4"},
  };
  s["CHolonomicVFF"] = {
      {"TARGET_SLOW_APPROACHING_DISTANCE", "0.1"},
      {"TARGET_ATTRACTIVE_FORCE", "20"},
  };
  s["CMultiObjectiveMotionOptimizerBase"] = {
      {"score1_name", "target_distance"},
      {"score1_formula",
       "var effective_trg_d_norm := max(0,target_d_norm-move_cur_d); "
       "if(collision_free_distance>effective_trg_d_norm, 1/(1+effective_trg_d_norm^2), 0)"},
      {"score2_name", "collision_free_distance_score"},
      {"score2_formula",
       "var effective_trg_d_norm := max(0,target_d_norm-move_cur_d); "
       "if(collision_free_distance>(effective_trg_d_norm+0.05), 1.0, collision_free_distance)"},
      {"score3_name", "euclidean_nearness"},
      {"score3_formula", "1/(1+dist_eucl_min^2)"},
      {"score4_name", "hysteresis_score"},
      {"score4_formula", "hysteresis"},
      {"score5_name", "path_index_near_target"},
      {"score5_formula",
       "var dif:=abs(target_k-move_k); if (dif>(num_paths/2)) { dif:=num_paths-dif; }; "
       "exp(-abs(dif/(num_paths/10.0)))"},
      {"score6_name", "ptg_priority_score"},
      {"score6_formula", "ptg_priority"},
      {"scores_to_normalize", ""},
  };
  s["CMultiObjMotionOpt_Scalarization"] = {
      {"scalar_score_formula",
       "ptg_priority_score*(0.3*target_distance+0.5*collision_free_distance_score+8.0*euclidean_nearness+"
       "0.1*hysteresis_score+0.2*path_index_near_target)"},
  };
  return s;
}

namespace internal {

void FillMrptConfig(const PtgAvoidanceOptions& options, mrpt::config::CConfigFileBase& config) {
  for (const auto& [section, keys] : options.mrpt) {
    for (const auto& [key, value] : keys) config.write(section, key, value);
  }
  config.write("CAbstractPTGBasedReactive", "holonomic_method",
               std::string(HolonomicMethodName(options.holonomic_method)));
  // A regular polygon whose inscribed circle is the robot's disk.
  const int n = options.robot_shape_vertices;
  const double circumradius = options.robot_radius_m / std::cos(M_PI / n);
  std::string xs, ys;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * (i + 0.5) / n;
    xs += config::FormatNumber(circumradius * std::cos(a)) + " ";
    ys += config::FormatNumber(circumradius * std::sin(a)) + " ";
  }
  config.write("CReactiveNavigationSystem", "RobotModel_shape2D_xs", xs);
  config.write("CReactiveNavigationSystem", "RobotModel_shape2D_ys", ys);
  config.write("CReactiveNavigationSystem", "RobotModel_circular_shape_radius",
               config::FormatNumber(options.robot_radius_m));
}

std::optional<MrptConfigProblem> CheckMrptSections(const PtgAvoidanceOptions& options) {
  const auto& known = PtgAvoidanceOptions::MrptSectionNames();
  for (const auto& [section, keys] : options.mrpt) {
    if (std::find(known.begin(), known.end(), section) == known.end()) {
      auto hint = config::SuggestName(section, known);
      return MrptConfigProblem{section, "",
                               "not a section MRPT's CReactiveNavigationSystem reads" +
                                   (hint ? " (did you mean [" + *hint + "]?)" : std::string())};
    }
    for (const OwnedKey& owned : kOwnedKeys) {
      if (section == owned.section && keys.count(owned.key)) {
        return MrptConfigProblem{section, owned.key,
                                 std::string("set by [navigation_ptg] ") + owned.owner + ", not here"};
      }
    }
  }

  RecordingConfig config;
  FillMrptConfig(options, config);
  RobotLink no_robot(nullptr);
  mrpt::nav::CReactiveNavigationSystem navigator(no_robot, false, false, "");
  navigator.logging_enable_console_output = false;
  navigator.setMinLoggingLevel(mrpt::system::LVL_ERROR);
  try {
    navigator.loadConfigFile(config);
    // The sections this configuration does not use, each by its component.
    for (HolonomicMethod m : {HolonomicMethod::kND, HolonomicMethod::kFullEval, HolonomicMethod::kVFF}) {
      if (m == options.holonomic_method || !options.mrpt.count(HolonomicMethodName(m))) continue;
      auto method = mrpt::nav::CAbstractHolonomicReactiveMethod::Factory(HolonomicMethodName(m));
      if (method) method->initialize(config);
    }
    if (options.mrpt.count("CPointCloudFilterByDistance")) {
      mrpt::maps::CPointCloudFilterByDistance filter;
      filter.options.loadFromConfigFile(config, "CPointCloudFilterByDistance");
    }
  } catch (const std::exception& e) {
    return MrptConfigProblem{"", "", "MRPT's navigator rejects the configuration: " + MrptMessage(e)};
  }

  // MRPT's writer pads the keys it saves, and the padded names do not read
  // back until the text is parsed again.
  mrpt::config::CConfigFileMemory written;
  navigator.saveConfigFile(written);
  const mrpt::config::CConfigFileMemory saved(written.getContent());
  for (const auto& [section, keys] : options.mrpt) {
    for (const auto& [key, value] : keys) {
      if (!config.WasRead(section, key)) {
        std::vector<std::string> asked;
        for (const auto& [s, k] : config.reads()) {
          if (s == section) asked.push_back(k);
        }
        const auto hint = config::SuggestName(key, asked);
        return MrptConfigProblem{section, key,
                                 "unknown key: MRPT does not read it in this configuration" +
                                     (hint ? " (did you mean \"" + *hint + "\"?)" : std::string())};
      }
      if (!saved.keyExists(section, key)) continue;
      const std::string as_saved = Trimmed(saved.read_string(section, key, ""));
      double d = 0.0;
      bool b = false;
      switch (KindOf(as_saved)) {
        case Kind::kNumber:
          if (config::ParseDouble(value, d)) {
            return MrptConfigProblem{section, key, config::QuoteValue(value) + ": expected a number"};
          }
          break;
        case Kind::kBool:
          if (config::ParseBool(value, b)) {
            return MrptConfigProblem{section, key, config::QuoteValue(value) + ": expected true or false"};
          }
          break;
        case Kind::kOther: break;
      }
    }
  }
  return std::nullopt;
}

}  // namespace internal
}  // namespace evermap::navigation
