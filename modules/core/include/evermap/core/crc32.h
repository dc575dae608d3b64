// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320): the same value as
// zlib's crc32(), gzip, PNG and Ethernet. Used by the evermap container to
// checksum its header and every chunk.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace evermap {

// CRC-32 of `data`. Incremental: Crc32(b, Crc32(a)) == Crc32(a + b), and the
// default seed 0 starts a new checksum. Crc32("123456789") == 0xCBF43926.
uint32_t Crc32(std::span<const uint8_t> data, uint32_t seed = 0);
uint32_t Crc32(std::string_view data, uint32_t seed = 0);

}  // namespace evermap
