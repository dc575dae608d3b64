// The MRPT side of PtgAvoidanceOptions: the built-in sections, the
// configuration MRPT's navigator loads, and the check that every key of the
// MRPT sections is one MRPT actually reads.
//
// How the check works: MRPT's loaders (loadFromConfigFile and friends) read
// every key through CConfigFileBase::readString. RecordingConfig overrides it
// to remember each (section, key) asked for, the configuration is loaded
// into a throwaway CReactiveNavigationSystem (on a RobotLink without robot:
// loading touches no robot and builds no PTG grid), and the sections MRPT
// would skip for this configuration (the holonomic methods not chosen, the
// obstacle filter when disabled) are loaded into their own components. Any
// key of the options that nobody asked for is unknown to MRPT. The set is
// exactly what MRPT 2.5.8 reads for this configuration, dynamic names
// (PTG3_K, PHASE2_FACTORS, score5_formula) included, with no hand-kept
// whitelist to go stale. Then MRPT's saved settings give each scalar key its
// kind, so a number or a bool is parsed strictly (MRPT would read "12xyz"
// as 12).
#pragma once

#include <optional>
#include <set>
#include <string>
#include <utility>

#include <mrpt/config/CConfigFileMemory.h>

#include "evermap/navigation/ptg_avoidance.h"

namespace evermap::navigation::internal {

// A CConfigFileMemory that records every (section, key) read from it.
class RecordingConfig : public mrpt::config::CConfigFileMemory {
 public:
  const std::set<std::pair<std::string, std::string>>& reads() const { return reads_; }
  bool WasRead(const std::string& section, const std::string& key) const {
    return reads_.count({section, key}) > 0;
  }

 protected:
  std::string readString(const std::string& section, const std::string& name, const std::string& default_value,
                         bool fail_if_not_found) const override {
    reads_.insert({section, name});
    return CConfigFileMemory::readString(section, name, default_value, fail_if_not_found);
  }

 private:
  mutable std::set<std::pair<std::string, std::string>> reads_;
};

// options.mrpt plus the keys [navigation_ptg] owns: holonomic_method, the
// robot polygon and radius.
void FillMrptConfig(const PtgAvoidanceOptions& options, mrpt::config::CConfigFileBase& config);

// What is wrong with the MRPT sections, if anything: the section and key it
// concerns (key empty for a whole section or for MRPT's loader refusing the
// configuration) and why.
struct MrptConfigProblem {
  std::string section;
  std::string key;
  std::string message;
};
std::optional<MrptConfigProblem> CheckMrptSections(const PtgAvoidanceOptions& options);

}  // namespace evermap::navigation::internal
