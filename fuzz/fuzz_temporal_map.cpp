// libFuzzer target: arbitrary bytes as a temporal map `.evtm`
// (temporal_map.h: ParseTemporalMap), as given and reframed with valid CRCs
// (fuzz_support.h) so that the OPTS and PLAC payload decoders (octree keys,
// spectral arrays) see the mutations.
//
// Properties checked: loading never crashes, reads out of bounds or sizes
// an allocation by an unchecked count; every rejection is an
// evermap::Error; a loaded map predicts without fault at every order, and
// saves to bytes that load and save again to the same bytes.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "evermap/temporal/temporal_map.h"
#include "fuzz_support.h"

namespace {

using evermap::temporal::ParseTemporalMap;
using evermap::temporal::SerializeTemporalMap;
using evermap::temporal::TemporalMap;

void Check(const std::vector<uint8_t>& file) {
  const auto map = evermap::fuzz::Attempt([&] { return ParseTemporalMap(file, "fuzz.evtm"); });
  if (!map) return;
  for (const auto& place : map->places) {
    for (int order = 0; order <= map->octree.max_order; ++order) {
      for (const float p : place.PredictAll(1.8e9, order)) {
        if (!(p >= 0.0f && p <= 1.0f)) __builtin_trap();  // probabilities, clamped
      }
    }
  }
  const std::vector<uint8_t> saved = SerializeTemporalMap(*map);
  if (SerializeTemporalMap(ParseTemporalMap(saved, "re-saved.evtm")) != saved) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  for (const std::vector<uint8_t>& file : evermap::fuzz::ContainerForms(std::span(data, size))) Check(file);
  return 0;
}
