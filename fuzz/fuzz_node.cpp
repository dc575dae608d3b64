// libFuzzer target: the map bundle's node codec (modules/map/src/
// node_codec.h): arbitrary bytes as one NODE payload (DecodeNode), and as a
// nodes.evmn ("EVMN", DecodeNodes) or map.evmm ("EVMM", DecodeMapInfo)
// container, both as given and reframed with valid CRCs (fuzz_support.h).
//
// Properties checked: decoding never crashes, reads out of bounds or sizes
// an allocation by an unchecked count (ASan would report it); every
// rejection is an evermap::Error; whatever decodes re-encodes to bytes that
// decode to an equal value (a failure there is a trap, or an Error that
// escapes).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "evermap/core/byte_io.h"
#include "evermap/core/container.h"
#include "evermap/map/hybrid_map.h"
#include "fuzz_support.h"
#include "node_codec.h"

namespace {

using evermap::ByteReader;
using evermap::ByteWriter;
using evermap::Container;
using evermap::fuzz::Attempt;
using evermap::map::HybridMap;
using evermap::map::MapNode;
namespace codec = evermap::map::internal;

void CheckNodePayload(std::span<const uint8_t> bytes) {
  const auto node = Attempt([&] {
    ByteReader in(bytes, "fuzz NODE");
    return codec::DecodeNode(in);
  });
  if (!node) return;
  ByteWriter out;
  codec::EncodeNode(*node, out);
  ByteReader again(out.bytes(), "re-encoded NODE");
  if (!(codec::DecodeNode(again) == *node)) __builtin_trap();
  again.ExpectEnd();
}

void CheckNodes(const std::vector<uint8_t>& file) {
  const auto map = Attempt([&] {
    const Container c = Container::Parse(file, "fuzz.evmn", codec::kNodesKind, codec::kNodesVersion);
    HybridMap m;
    codec::DecodeNodes(c, m);
    return m;
  });
  if (!map) return;
  const std::vector<uint8_t> bytes = codec::EncodeNodes(*map).Serialize();
  HybridMap again;
  codec::DecodeNodes(Container::Parse(bytes, "re-encoded.evmn", codec::kNodesKind, codec::kNodesVersion), again);
  if (!(again == *map)) __builtin_trap();
}

void CheckMapInfo(const std::vector<uint8_t>& file) {
  const auto map = Attempt([&] {
    const Container c = Container::Parse(file, "fuzz.evmm", codec::kMapKind, codec::kMapVersion);
    HybridMap m;
    codec::DecodeMapInfo(c, m);
    return m;
  });
  if (!map) return;
  (void)map->Validate();  // the bundle loader's next step; a message, never a throw
  const std::vector<uint8_t> bytes = codec::EncodeMapInfo(*map).Serialize();
  HybridMap again;
  codec::DecodeMapInfo(Container::Parse(bytes, "re-encoded.evmm", codec::kMapKind, codec::kMapVersion), again);
  if (!(again == *map)) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::span<const uint8_t> bytes(data, size);
  CheckNodePayload(bytes);
  for (const std::vector<uint8_t>& file : evermap::fuzz::ContainerForms(bytes)) {
    CheckNodes(file);
    CheckMapInfo(file);
  }
  return 0;
}
