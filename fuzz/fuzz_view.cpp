// libFuzzer target: arbitrary bytes as a view payload (DecodeView, behind the
// container's CRCs, which random bytes rarely get past) and as a view file.
#include <cstddef>
#include <cstdint>
#include <span>

#include "evermap/core/byte_io.h"
#include "evermap/core/error.h"
#include "evermap/vision/spherical_view.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::span<const uint8_t> bytes(data, size);
  using namespace evermap;
  try {
    ByteReader r(bytes, "fuzz");
    const vision::SphericalView view = vision::DecodeView(r);
    // A decoded view must re-encode to a view that decodes equal.
    ByteWriter w;
    vision::EncodeView(view, w);
    ByteReader again(w.bytes(), "re-encoded");
    if (!(vision::DecodeView(again) == view)) __builtin_trap();
  } catch (const Error&) {
  }
  try {
    (void)vision::ParseViewFile(bytes, "fuzz");
  } catch (const Error&) {
  }
  return 0;
}
