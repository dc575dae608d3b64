#include "evermap/memory/memory_options.h"

#include "evermap/core/ini.h"
#include "evermap/core/option_table.h"
#include "evermap/core/options.h"

namespace evermap::memory {

namespace {
const config::OptionTable<MemoryOptions>& MemoryTable() {
  const config::Range stages = config::Range::Closed(1, kMaxStages);
  static const config::OptionTable<MemoryOptions> table = {
      config::Integer("stm_stages", &MemoryOptions::stm_stages, stages),
      config::Integer("ltm_stages", &MemoryOptions::ltm_stages, stages),
  };
  return table;
}
}  // namespace

MemoryOptions MemoryOptions::FromConfig(const config::IniSection& s) {
  return config::ReadOptions(s, MemoryTable());
}

std::optional<std::string> MemoryOptions::Validate() const {
  return config::ValidateOptions(*this, MemoryTable()).Error();
}

}  // namespace evermap::memory
