// FeatureMemory <-> bytes (format in feature_memory.h).
#include <string>

#include "evermap/core/byte_io.h"
#include "evermap/memory/feature_memory.h"

namespace evermap::memory {

void EncodeMemory(const FeatureMemory& memory, ByteWriter& out) {
  out.U8(static_cast<uint8_t>(memory.options().stm_stages));
  out.U8(static_cast<uint8_t>(memory.options().ltm_stages));
  out.VarU64(memory.updates());
  out.VarU64(memory.size());
  FeatureId previous = 0;
  for (const MemoryEntry& e : memory.entries()) {
    out.VarU64(e.id - previous);
    out.U8(static_cast<uint8_t>(static_cast<unsigned>(e.state.store) << 7 | e.state.stage));
    previous = e.id;
  }
}

FeatureMemory DecodeMemory(ByteReader& in) {
  MemoryOptions options;
  const size_t options_at = in.offset();
  options.stm_stages = in.U8();
  options.ltm_stages = in.U8();
  if (auto error = options.Validate()) in.FailAt(options_at, "memory options: " + *error);
  const uint64_t updates = in.VarU64();
  // Each entry takes at least two bytes (a varint and the state byte).
  const uint64_t count = in.ReadCount(2, "memory entries");
  std::vector<MemoryEntry> entries;
  entries.reserve(static_cast<size_t>(count));
  FeatureId id = 0;
  for (uint64_t i = 0; i < count; ++i) {
    const size_t at = in.offset();
    const uint64_t delta = in.VarU64();
    if (i > 0 && delta == 0) in.FailAt(at, "memory entry " + std::to_string(i) + ": repeated id");
    if (delta > UINT64_MAX - id) in.FailAt(at, "memory entry " + std::to_string(i) + ": id overflows");
    id += delta;
    const uint8_t packed = in.U8();
    const auto store = static_cast<Store>(packed >> 7);
    const auto stage = static_cast<uint8_t>(packed & 0x7f);
    const int stages = store == Store::kLongTerm ? options.ltm_stages : options.stm_stages;
    if (stage < 1 || stage > stages) {
      in.FailAt(at, "memory entry " + std::to_string(i) + ": stage " + std::to_string(stage) +
                        " outside 1.." + std::to_string(stages));
    }
    entries.push_back({id, {store, stage}});
  }
  return FeatureMemory::FromEntries(options, std::move(entries), updates);
}

}  // namespace evermap::memory
