// Exports of a place's map predicted at one time: a standard OctoMap `.bt`
// (octovis), an MRPT `.3Dscene`, PNG slices, a "dynamics" PNG and the
// memory report. Every file is written atomically.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "evermap/temporal/place_map.h"

namespace evermap::temporal {

struct CellCounts {
  uint64_t occupied = 0;  // p >= threshold
  uint64_t free = 0;
};

CellCounts CountCells(std::span<const float> p, double threshold = 0.5);

// A standard octomap::OcTree with the log-odds of p for every cell, written
// with writeBinary (maximum-likelihood occupied/free bits, what octovis
// shows). Returns the counts written.
CellCounts WriteOctomapBt(const PlaceMap& place, std::span<const float> p, const std::string& path);
// The same tree as the bytes of a .bt file.
std::vector<uint8_t> EncodeOctomapBt(const PlaceMap& place, std::span<const float> p);

// Horizontal slice through the cells at height z_m: one pixel per cell,
// scaled up to at least 400 px; occupied black, free white (grey by p),
// unknown (no cell) mid-blue. PNG via cv::imencode + atomic write.
void WritePngSlice(const PlaceMap& place, std::span<const float> p, double z_m, const std::string& path);

// Top view of every cell column coloured by the dominant period of its
// most dynamic cell: hue from 2 h (red) over 1 day (green) to 1 week
// (blue), brightness by amplitude; static columns grey, unknown black.
void WriteDynamicsPng(const PlaceMap& place, const std::string& path);

// Occupied cells (p >= 0.5) as coloured points in an mrpt::opengl scene
// (colour by height), plus the place frame axes; `.3Dscene` for SceneViewer3D.
void Write3DScene(const PlaceMap& place, std::span<const float> p, const std::string& path);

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
