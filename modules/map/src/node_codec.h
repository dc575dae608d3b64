// Binary payloads of the map bundle's container files (map_bundle.h):
// nodes.evmn ("EVMN", one "NODE" chunk per node) and map.evmm ("EVMM":
// "MOPT" memory options, "DAYS" applied days, "META" teach source + created,
// "POSE" root + node poses, "EDGE" edges with kind and full information
// matrix). Internal to the map module.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "evermap/core/container.h"
#include "evermap/map/hybrid_map.h"

namespace evermap::map::internal {

inline constexpr FourCC kNodesKind{"EVMN"};
inline constexpr uint32_t kNodesVersion = 1;
inline constexpr FourCC kNodeTag{"NODE"};

inline constexpr FourCC kMapKind{"EVMM"};
inline constexpr uint32_t kMapVersion = 1;

// NODE payload: VarU64 id, I64 created, static view (EncodeView), memory
// (EncodeMemory), VarU64 id count + ascending ids as deltas, feature view
// (EncodeView), VarU64 next id, VarU64 day count + day records.
void EncodeNode(const MapNode& node, ByteWriter& out);
// DataError (naming the reader's context and byte) on any invalid field.
MapNode DecodeNode(ByteReader& in);

// The whole node table as an EVMN container.
ContainerWriter EncodeNodes(const HybridMap& map);
// Decodes every NODE chunk into map.nodes; DataError on a repeated id.
void DecodeNodes(const Container& container, HybridMap& map);

// Everything but the node table as an EVMM container.
ContainerWriter EncodeMapInfo(const HybridMap& map);
void DecodeMapInfo(const Container& container, HybridMap& map);

}  // namespace evermap::map::internal
