// libFuzzer target: arbitrary bytes as a map bundle's manifest.json
// (modules/map/src/manifest.h: ParseManifest, IsBundleManifest).
//
// Properties checked: neither function crashes or lets anything but an
// evermap::Error escape (nlohmann's own exceptions included); a manifest
// that parses is re-formatted by FormatManifest into text that parses to the
// same fields and is recognised by IsBundleManifest.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_support.h"
#include "manifest.h"

namespace {

using evermap::map::BundleManifest;

bool SameFields(const BundleManifest& a, const BundleManifest& b) {
  return a.format_version == b.format_version && a.creator.software == b.creator.software &&
         a.creator.version == b.creator.version && a.saved_utc == b.saved_utc && a.nodes == b.nodes &&
         a.edges == b.edges && a.applied_days == b.applied_days && a.ltm_features == b.ltm_features &&
         a.stm_features == b.stm_features && a.files.size() == b.files.size();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace internal = evermap::map::internal;
  if (size > internal::kMaxManifestBytes) return 0;  // the bundle reader refuses larger files first
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  (void)internal::IsBundleManifest(text);
  const auto manifest =
      evermap::fuzz::Attempt([&] { return internal::ParseManifest(text, "fuzz/manifest.json"); });
  if (!manifest) return 0;
  const std::string again = internal::FormatManifest(*manifest);
  if (!internal::IsBundleManifest(again)) __builtin_trap();
  if (!SameFields(internal::ParseManifest(again, "re-formatted manifest.json"), *manifest)) __builtin_trap();
  return 0;
}
