// libFuzzer target: arbitrary bytes as a model file and as raw model
// payloads (the part behind the container's CRCs, which random bytes rarely
// get past).
#include <cstddef>
#include <cstdint>
#include <span>

#include "evermap/core/byte_io.h"
#include "evermap/core/error.h"
#include "evermap/spectral/model_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::span<const uint8_t> bytes(data, size);
  using namespace evermap;
  try {
    spectral::DecodeModel(bytes, "fuzz");
  } catch (const Error&) {
  }
  try {
    ByteReader r(bytes, "fuzz");
    const auto m = spectral::UniformModel::Deserialize(r);
    for (int64_t i = 0; i < m.sample_count() && i < 64; ++i) (void)m.RetrieveSample(i);
    (void)m.Estimate(0.0);
  } catch (const Error&) {
  }
  try {
    ByteReader r(bytes, "fuzz");
    const auto m = spectral::NonUniformModel::Deserialize(r);
    (void)m.Estimate(0.0);
  } catch (const Error&) {
  }
  return 0;
}
