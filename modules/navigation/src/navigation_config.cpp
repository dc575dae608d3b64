#include "evermap/navigation/navigation_config.h"

#include "evermap/core/options_file.h"

namespace evermap::navigation {

NavigationConfig NavigationConfig::Load(const std::string& ini_path) {
  NavigationConfig c;
  config::OptionsFile file(ini_path);
  file.Read("navigation", c.navigator)
      .Read("navigation_route", c.guide)
      .Read("navigation_heading", c.heading)
      .Read("navigation_paper_avoidance", c.paper);
  if (file.ini()) c.ptg = PtgAvoidanceOptions::FromIni(*file.ini());
  file.Finish();
  return c;
}

std::unique_ptr<DriveStrategy> MakeDriveStrategy(AvoidStrategy avoid, const NavigationConfig& config,
                                                 mrpt::nav::CRobot2NavInterface& robot, const Logger* log) {
  if (avoid == AvoidStrategy::kPtg) return std::make_unique<PtgAvoidance>(config.ptg, robot, log);
  return std::make_unique<PaperAvoidance>(config.paper);
}

}  // namespace evermap::navigation
