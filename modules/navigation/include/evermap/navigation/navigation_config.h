// The navigation INI (ini/navigation.ini) as one value, and the drive
// strategy it selects. Sections, all optional, read strictly:
//   [navigation]                  NavigatorOptions (route_navigator.h): avoid, speed, control period, timeout
//   [navigation_route]            RouteGuideOptions (route_guide.h): votes, lateral gain, progression, goal
//   [navigation_heading]          HeadingOptions (visual_heading.h): how long a heading is held
//   [navigation_paper_avoidance]  PaperAvoidanceOptions (paper_avoidance.h): the sonar rules
//   [navigation_ptg] and MRPT's navigator sections  PtgAvoidanceOptions (ptg_avoidance.h)
#pragma once

#include <memory>
#include <string>

#include "evermap/navigation/drive_strategy.h"
#include "evermap/navigation/paper_avoidance.h"
#include "evermap/navigation/ptg_avoidance.h"
#include "evermap/navigation/route_guide.h"
#include "evermap/navigation/route_navigator.h"
#include "evermap/navigation/visual_heading.h"

namespace evermap {
class Logger;
}

namespace evermap::navigation {

struct NavigationConfig {
  NavigatorOptions navigator;
  RouteGuideOptions guide;
  HeadingOptions heading;
  PaperAvoidanceOptions paper;
  PtgAvoidanceOptions ptg;

  // In-code defaults when `ini_path` is empty; otherwise the file, strictly
  // (unknown sections or keys are a ConfigError naming them).
  static NavigationConfig Load(const std::string& ini_path);
};

// The strategy of `avoid` (usually config.navigator.avoid) for `robot`,
// which must outlive it. ConfigError for invalid options.
std::unique_ptr<DriveStrategy> MakeDriveStrategy(AvoidStrategy avoid, const NavigationConfig& config,
                                                 mrpt::nav::CRobot2NavInterface& robot,
                                                 const Logger* log = nullptr);

}  // namespace evermap::navigation
