// Binary payloads of the map bundle's container files (map_bundle.h):
// nodes.evmn ("EVMN", one "NODE" chunk per node) and map.evmm ("EVMM":
// "MOPT" memory options, "DAYS" applied days (v2: as runs), "META" teach
// source + created,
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
// v1: no folded days; v2 (history_days): NODE ends with the folded days.
inline constexpr uint32_t kNodesVersion = 2;
inline constexpr FourCC kNodeTag{"NODE"};

inline constexpr FourCC kMapKind{"EVMM"};
// v1: DAYS lists every applied day; v2: DAYS holds runs [first, last]
// (day_runs.h). Both load.
inline constexpr uint32_t kMapVersion = 2;
// Most applied days a map.evmm may hold (about 2700 years of daily updates).
inline constexpr uint64_t kMaxAppliedDays = 1'000'000;

// NODE payload: VarU64 id, I64 created, static view (EncodeView), memory
// (EncodeMemory), VarU64 id count + ascending ids as deltas, feature view
// (EncodeView), VarU64 next id, VarU64 day count + day records, and (v2)
// the folded days: VarU64 count, then, when > 0, VarI64 first day, VarU64
// last - first and the five VarU64 sums (node.h FoldedDays). Always writes
// the current version.
void EncodeNode(const MapNode& node, ByteWriter& out);
// DataError (naming the reader's context and byte) on any invalid field.
// `version` is the EVMN container's (v1 payloads have no folded days).
MapNode DecodeNode(ByteReader& in, uint32_t version = kNodesVersion);

// The whole node table as an EVMN container.
ContainerWriter EncodeNodes(const HybridMap& map);
// Decodes every NODE chunk into map.nodes; DataError on a repeated id.
void DecodeNodes(const Container& container, HybridMap& map);

// Everything but the node table as an EVMM container.
ContainerWriter EncodeMapInfo(const HybridMap& map);
void DecodeMapInfo(const Container& container, HybridMap& map);

}  // namespace evermap::map::internal
