#include "evermap/memory/memory_options.h"

#include "evermap/core/ini.h"
#include "evermap/core/options.h"

namespace evermap::memory {

using config::Range;

MemoryOptions MemoryOptions::FromConfig(const config::IniSection& s) {
  MemoryOptions o;
  const Range stages = Range::Closed(1, kMaxStages);
  o.stm_stages = static_cast<int>(s.GetInt("stm_stages", o.stm_stages, stages));
  o.ltm_stages = static_cast<int>(s.GetInt("ltm_stages", o.ltm_stages, stages));
  return o;
}

std::optional<std::string> MemoryOptions::Validate() const {
  const Range stages = Range::Closed(1, kMaxStages);
  return config::Validator()
      .CheckRange("stm_stages", stm_stages, stages)
      .CheckRange("ltm_stages", ltm_stages, stages)
      .Error();
}

}  // namespace evermap::memory
