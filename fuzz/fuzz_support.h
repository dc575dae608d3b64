// Helpers shared by the fuzz targets (header only, core types only).
//
// Attempt: runs a decoder and turns an evermap::Error (the expected way to
// reject bad bytes) into nullopt; every other exception escapes, so the
// fuzzer (or the seeded-mutation driver) reports it as a crash.
//
// ReframeContainer: random bytes rarely get past the container's CRC-32s,
// so a container-based target also decodes a "reframed" copy of its input:
// the bytes walked as a container layout (magic, kind, version, then tag +
// length + payload + CRC chunks up to the end chunk) without checking
// anything, and written again by ContainerWriter with correct CRCs. A
// length that overruns the input is cut to what remains. Mutations inside a
// chunk payload thus reach the payload decoder, which is what must hold up.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "evermap/core/container.h"
#include "evermap/core/error.h"

namespace evermap::fuzz {

template <class F>
auto Attempt(F&& decode) -> std::optional<decltype(decode())> {
  try {
    return decode();
  } catch (const evermap::Error&) {
    return std::nullopt;
  }
}

// The input with its header and chunk CRCs made valid (see above), or
// nullopt if it is too short to hold a container header.
inline std::optional<std::vector<uint8_t>> ReframeContainer(std::span<const uint8_t> bytes) {
  constexpr size_t kHeaderBytes = 20;
  if (bytes.size() < kHeaderBytes) return std::nullopt;
  const auto u32 = [&](size_t at) {
    uint32_t v;
    std::memcpy(&v, bytes.data() + at, sizeof v);
    return v;
  };
  ContainerWriter writer(FourCC::FromCode(u32(8)), u32(12));
  constexpr FourCC kEnd('E', 'N', 'D', '\0');
  size_t at = kHeaderBytes;
  while (bytes.size() - at >= 12) {
    const FourCC tag = FourCC::FromCode(u32(at));
    uint64_t length;
    std::memcpy(&length, bytes.data() + at + 4, sizeof length);
    at += 12;
    if (tag == kEnd) break;
    const size_t n = static_cast<size_t>(std::min<uint64_t>(length, bytes.size() - at));
    writer.Add(tag, bytes.subspan(at, n));
    at += n;
    at += std::min<size_t>(4, bytes.size() - at);  // the CRC, recomputed
  }
  return writer.Serialize();
}

// The input as it is, then (if it has a header) reframed.
inline std::vector<std::vector<uint8_t>> ContainerForms(std::span<const uint8_t> bytes) {
  std::vector<std::vector<uint8_t>> forms;
  forms.emplace_back(bytes.begin(), bytes.end());
  if (auto reframed = ReframeContainer(bytes)) forms.push_back(std::move(*reframed));
  return forms;
}

}  // namespace evermap::fuzz
