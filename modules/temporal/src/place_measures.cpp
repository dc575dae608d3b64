#include "evermap/temporal/place_measures.h"

namespace evermap::temporal {

CellCounts CountCells(std::span<const float> p, double threshold) {
  CellCounts c;
  for (float v : p) (v >= threshold ? c.occupied : c.free)++;
  return c;
}

MemoryReport Measure(const PlaceMap& place) {
  MemoryReport m;
  m.cells = place.cell_count();
  m.dynamic_cells = place.cells().dynamic_count();
  m.static_cells = m.cells - m.dynamic_cells;
  m.octree_bytes = place.OctreeBytes();
  m.fixed_bytes = place.cells().FixedBytes();
  m.spectral_bytes = place.SpectralBytes() - m.fixed_bytes;
  if (m.cells > 0) {
    m.node_bytes_per_cell = static_cast<double>(m.octree_bytes) / static_cast<double>(m.cells);
    m.spectral_bytes_per_cell = static_cast<double>(m.spectral_bytes) / static_cast<double>(m.cells);
  }
  m.raw_bits = place.stats().samples;
  const uint64_t total = m.spectral_bytes + m.fixed_bytes;
  if (total > 0) m.compression_ratio = static_cast<double>(m.raw_bits) / 8.0 / static_cast<double>(total);
  return m;
}

}  // namespace evermap::temporal
