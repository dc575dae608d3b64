// Measurements of a place's temporal map: how many cells a prediction calls
// occupied, and what the map costs in memory (octree nodes, spectral
// models) against the raw occupancy bits it summarises. The exports of a
// place (files for people and other tools) live in the export module
// (temporal_export.h there).
#pragma once

#include <cstdint>
#include <span>

#include "evermap/temporal/place_map.h"

namespace evermap::temporal {

struct CellCounts {
  uint64_t occupied = 0;  // p >= threshold
  uint64_t free = 0;
};

CellCounts CountCells(std::span<const float> p, double threshold = 0.5);

struct MemoryReport {
  uint64_t cells = 0;
  uint64_t static_cells = 0;
  uint64_t dynamic_cells = 0;
  uint64_t octree_bytes = 0;        // OctoMap's node memory
  uint64_t spectral_bytes = 0;      // the SpectralArray's per-cell arrays
  uint64_t fixed_bytes = 0;         // its shared part (candidate table), independent of the cells
  double node_bytes_per_cell = 0;   // octree bytes / cells
  double spectral_bytes_per_cell = 0;
  double static_cell_bytes = 2.0;   // beyond the octree node: the 16-bit gain
  uint64_t raw_bits = 0;            // one bit per cell sample (occupied/free)
  double compression_ratio = 0;     // raw bits / 8 / (spectral + fixed bytes)
};
MemoryReport Measure(const PlaceMap& place);

}  // namespace evermap::temporal
