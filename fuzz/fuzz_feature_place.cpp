// libFuzzer target: arbitrary bytes as a spectral feature place file
// `.evpl` (feature_place_file.h: ParseFeaturePlaceFile, with its IMAG
// chunks), as given and reframed with valid CRCs (fuzz_support.h) so that
// the OPTS, PLAC and IMAG payload decoders see the mutations.
//
// Properties checked: loading never crashes, reads out of bounds or sizes
// an allocation by an unchecked count; every rejection is an
// evermap::Error; a fitted place predicts without fault at every order; a
// loaded file saves to bytes that load and save again to the same bytes.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "evermap/temporal/feature_place_file.h"
#include "fuzz_support.h"

namespace {

using evermap::temporal::FeaturePlaceFile;
using evermap::temporal::ParseFeaturePlaceFile;
using evermap::temporal::SerializeFeaturePlaceFile;

void Check(const std::vector<uint8_t>& bytes) {
  const auto file = evermap::fuzz::Attempt([&] { return ParseFeaturePlaceFile(bytes, "fuzz.evpl"); });
  if (!file) return;
  for (size_t i = 0; i < file->map.size(); ++i) {
    const auto& place = file->map.place(i);
    if (!place.fitted()) continue;
    for (int order = 0; order <= place.max_order(); ++order) {
      const std::vector<float> p = place.Predict(1.8e9, order);
      if (p.size() != place.feature_count()) __builtin_trap();
    }
  }
  const std::vector<uint8_t> saved = SerializeFeaturePlaceFile(file->map, file->images);
  const FeaturePlaceFile again = ParseFeaturePlaceFile(saved, "re-saved.evpl");
  if (SerializeFeaturePlaceFile(again.map, again.images) != saved) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  for (const std::vector<uint8_t>& file : evermap::fuzz::ContainerForms(std::span(data, size))) Check(file);
  return 0;
}
