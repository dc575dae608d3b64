#include "evermap/core/crc32.h"

#include <zlib.h>

namespace evermap {

uint32_t Crc32(std::span<const uint8_t> data, uint32_t seed) {
  // zlib returns the initial value 0 (not `seed`) for a null buffer, which
  // an empty span may have, so empty input is handled here.
  if (data.empty()) return seed;
  // crc32_z takes a size_t length, so no 4 GiB splitting is needed.
  return static_cast<uint32_t>(
      ::crc32_z(seed, reinterpret_cast<const Bytef*>(data.data()), data.size()));
}

uint32_t Crc32(std::string_view data, uint32_t seed) {
  return Crc32(std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(data.data()), data.size()),
               seed);
}

}  // namespace evermap
