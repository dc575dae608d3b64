// Exports of a place's temporal map predicted at one time (architecture.md,
// `export`): a standard OctoMap `.bt` (octovis), PNG slices, a "dynamics"
// PNG and an MRPT `.3Dscene`. `p` is the prediction of every cell, by cell
// index (temporal::PlaceMap::PredictAll); a `p` of another size is a
// UsageError. Every file is written atomically (core/atomic_file.h).
// OctoMap, OpenCV and MRPT stay inside the implementation files.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "evermap/temporal/place_map.h"
#include "evermap/temporal/place_measures.h"

namespace evermap::exporting {

// ---- .bt ---------------------------------------------------------------------
// A standard octomap::OcTree with the log-odds of p (clamped to
// [0.001, 0.999]) for every cell, as written by writeBinary (maximum-
// likelihood occupied/free bits, what octovis shows).
std::vector<uint8_t> EncodeOctomapBt(const temporal::PlaceMap& place, std::span<const float> p);
// Writes it; returns the counts of p (temporal::CountCells).
temporal::CellCounts WriteOctomapBt(const temporal::PlaceMap& place, std::span<const float> p,
                                    const std::string& path);

// ---- PNG slice ---------------------------------------------------------------
// Horizontal slice through the cells at height z_m: one pixel per cell of
// the place's x-y key range, north (+y) up, scaled up by an integer factor
// to at least 400 px; occupied black, free white (grey by p), no cell
// blue-grey; a legend band below.
std::vector<uint8_t> RenderSlicePng(const temporal::PlaceMap& place, std::span<const float> p, double z_m);
void WriteSlicePng(const temporal::PlaceMap& place, std::span<const float> p, double z_m, const std::string& path);

// ---- dynamics PNG --------------------------------------------------------------
// Top view of every cell column coloured by the dominant period of its
// most dynamic cell: hue from 2 h (red) over 1 day (green) to 1 week
// (blue), brightness by amplitude; static columns grey, unknown black; the
// same frame and scale as the slice; a legend band below.
std::vector<uint8_t> RenderDynamicsPng(const temporal::PlaceMap& place);
void WriteDynamicsPng(const temporal::PlaceMap& place, const std::string& path);

// ---- .3Dscene ------------------------------------------------------------------
// Occupied cells (p >= 0.5) as one coloured point cloud (colour by height:
// blue at 0 m to red at 2.5 m, point size 40 px per metre of resolution,
// clamped to 2..12 px), then the place frame axes (0.5 m); for SceneViewer3D.
// Objects in the scene: 2.
std::vector<uint8_t> EncodePlaceScene(const temporal::PlaceMap& place, std::span<const float> p);
void WritePlaceScene(const temporal::PlaceMap& place, std::span<const float> p, const std::string& path);

}  // namespace evermap::exporting
