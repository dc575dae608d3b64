// PtgAvoidanceOptions: [navigation_ptg] through an OptionTable, the MRPT
// sections through internal::CheckMrptSections (ptg_navigator_config.h).
#include <optional>
#include <string>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/option_table.h"
#include "evermap/navigation/ptg_avoidance.h"
#include "ptg_navigator_config.h"

namespace evermap::navigation {
namespace {

using O = PtgAvoidanceOptions;

const config::OptionTable<O>& Table() {
  static const config::OptionTable<O> table = {
      config::Number("target_distance_m", &O::target_distance_m, config::Range::Closed(0.5, 10.0)),
      config::Choice("holonomic_method", &O::holonomic_method,
                     {{"CHolonomicND", HolonomicMethod::kND},
                      {"CHolonomicFullEval", HolonomicMethod::kFullEval},
                      {"CHolonomicVFF", HolonomicMethod::kVFF}}),
      config::Number("robot_radius_m", &O::robot_radius_m, config::Range::OpenClosed(0.0, 2.0)),
      config::Integer("robot_shape_vertices", &O::robot_shape_vertices, config::Range::Closed(6, 64)),
      config::Angle("avoid_deviation_deg", &O::avoid_deviation_rad, config::Range::Closed(1.0, 90.0)),
      config::Number("avoid_release_s", &O::avoid_release_s, config::Range::Closed(0.0, 10.0)),
  };
  return table;
}

std::string Describe(const internal::MrptConfigProblem& p) {
  std::string where = p.section.empty() ? "" : "[" + p.section + "]";
  if (!p.key.empty()) where += " " + p.key;
  return where.empty() ? p.message : where + ": " + p.message;
}

}  // namespace

PtgAvoidanceOptions PtgAvoidanceOptions::FromIni(const config::IniFile& ini) {
  PtgAvoidanceOptions o;
  if (const auto own = ini.OptionalSection("navigation_ptg")) o = config::ReadOptions(*own, Table());
  for (const std::string& name : MrptSectionNames()) {
    const auto section = ini.OptionalSection(name);
    if (!section) continue;
    auto& keys = o.mrpt[name];
    keys.clear();  // a section in the file replaces the built-in one
    for (const std::string& key : section->Keys()) keys[key] = section->GetString(key);
  }
  if (const auto error = ValidateOptions(o, Table()).Error()) {
    config::ThrowInvalidOptions(ini.source() + " [navigation_ptg]", *error);
  }
  if (const auto problem = internal::CheckMrptSections(o)) {
    throw ConfigError(ini.source() + " " + Describe(*problem));
  }
  return o;
}

std::optional<std::string> PtgAvoidanceOptions::Validate() const {
  if (auto error = ValidateOptions(*this, Table()).Error()) return error;
  if (const auto problem = internal::CheckMrptSections(*this)) return Describe(*problem);
  return std::nullopt;
}

}  // namespace evermap::navigation
