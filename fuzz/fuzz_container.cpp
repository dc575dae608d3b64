// libFuzzer target: arbitrary bytes parsed as an evermap container.
//
// Properties checked: parsing never crashes, reads out of bounds or
// allocates by an unchecked length (ASan would report it); every rejection
// is an evermap::Error; a container that parses re-serializes to exactly the
// input bytes; decoding chunk payloads through ByteReader is equally safe.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <span>
#include <vector>

#include "evermap/core/byte_io.h"
#include "evermap/core/container.h"
#include "evermap/core/error.h"

namespace {

// Decodes a payload as a little made-up format: a header of fixed-width
// fields, then counted records, then a string. Errors are expected.
void ReadPayload(evermap::ByteReader reader) {
  try {
    (void)reader.U32();
    (void)reader.VarI64();
    const uint64_t count = reader.ReadCount(9, "records");
    for (uint64_t i = 0; i < count; ++i) {
      (void)reader.U8();
      (void)reader.F64();
    }
    (void)reader.String(1 << 20);
    const std::vector<double> values = reader.F64Vector("values");
    if (!values.empty() && reader.Bool()) (void)reader.F32();
    reader.ExpectEnd();
  } catch (const evermap::Error&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::span<const uint8_t> bytes(data, size);
  // Accept whatever kind the input claims, so the fuzzer gets past the kind
  // check; the wrong-kind path is exercised with a fixed expectation too.
  evermap::FourCC kind("EVTM");
  if (size >= 12) {
    uint32_t code;
    std::memcpy(&code, data + 8, sizeof code);
    kind = evermap::FourCC::FromCode(code);
  }
  try {
    (void)evermap::Container::Parse(bytes, "fuzz", evermap::FourCC("FREM"), 1);
  } catch (const evermap::Error&) {
  }
  try {
    const evermap::Container c =
        evermap::Container::Parse(bytes, "fuzz", kind, std::numeric_limits<uint32_t>::max());
    evermap::ContainerWriter writer(c.kind(), c.version());
    for (const evermap::ContainerChunk& chunk : c.chunks()) {
      writer.Add(chunk.tag, chunk.payload);
      ReadPayload(c.Reader(chunk));
    }
    if (writer.Serialize() != std::vector<uint8_t>(bytes.begin(), bytes.end())) {
      __builtin_trap();  // a valid container must re-serialize byte for byte
    }
    try {
      (void)c.Get(evermap::FourCC("DATA"));
    } catch (const evermap::Error&) {
    }
  } catch (const evermap::Error&) {
  }
  // The raw bytes through ByteReader as well.
  ReadPayload(evermap::ByteReader(bytes, "fuzz raw"));
  return 0;
}
