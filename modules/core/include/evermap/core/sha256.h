// SHA-256 (FIPS 180-4), for the per-file checksums of map bundle manifests.
// Incremental: Update() any number of times, then Finish() once.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace evermap {

using Sha256Digest = std::array<uint8_t, 32>;

// Uses the x86 SHA extensions (SHA-NI) when the CPU has them, else a
// portable implementation; both give the same digests.
class Sha256 {
 public:
  // `allow_hardware` = false forces the portable code (for tests).
  explicit Sha256(bool allow_hardware = true);
  // Whether this object uses the SHA extensions.
  bool hardware() const { return hardware_; }
  void Update(std::span<const uint8_t> bytes);
  void Update(std::string_view bytes);
  // The digest of everything passed to Update(). The object is reset to the
  // initial state afterwards, ready for a new message.
  Sha256Digest Finish();

 private:
  // Processes `blocks` consecutive 64-byte blocks.
  void Compress(const uint8_t* data, size_t blocks);

  std::array<uint32_t, 8> state_;
  std::array<uint8_t, 64> block_{};
  size_t block_used_ = 0;
  uint64_t total_bytes_ = 0;
  bool hardware_ = false;
};

// True if the CPU has the SHA extensions (and evermap uses them).
bool Sha256HardwareAvailable();

Sha256Digest Sha256Of(std::span<const uint8_t> bytes);
// Lower-case hex, 64 characters.
std::string Sha256Hex(std::span<const uint8_t> bytes);
std::string ToHex(const Sha256Digest& digest);

}  // namespace evermap
