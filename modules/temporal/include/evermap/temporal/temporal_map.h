// A temporal map: the spectral octrees of every place of a site, and its
// `.evtm` file (an evermap container, core/container.h, kind "EVTM").
//
// File layout, version 1 (little-endian, byte_io encodings):
//   chunk "OPTS": f64 resolution_m, f64 max_range_m, f64 min_range_m,
//                 VarU64 range_image_decimation, VarU64 max_order,
//                 candidate options (spectral::WriteCandidateOptions),
//                 f64 min_span_periods
//   chunk "PLAC", one per place:
//                 String name, f64 x_m, f64 y_m, f64 yaw_rad,
//                 VarU64 frames, registered, samples, occupied_samples,
//                 I64 first, I64 last,
//                 VarU64 P, f32[3P] reference cloud (x, y, z per point),
//                 VarU64 N, N × VarU64 key deltas (packed keys, strictly
//                 increasing; cell i has the i-th key),
//                 spectral::SpectralArray (N states)
// Loading validates everything into a temporary map before returning it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "evermap/temporal/place_map.h"
#include "evermap/temporal/temporal_options.h"

namespace evermap::config {
class IniFile;
}

namespace evermap::temporal {

struct TemporalMap {
  OctreeOptions octree;
  std::vector<PlaceMap> places;

  // The place named `name`, or nullptr.
  const PlaceMap* Find(const std::string& name) const;
};

// Writes atomically; IoError on failure.
void SaveTemporalMap(const TemporalMap& map, const std::string& path);
// IoError if unreadable, DataError naming the file, chunk and offset if
// corrupt, truncated or inconsistent.
TemporalMap LoadTemporalMap(const std::string& path);
// The same from bytes (`source` names them in messages).
TemporalMap ParseTemporalMap(std::vector<uint8_t> bytes, const std::string& source);
std::vector<uint8_t> SerializeTemporalMap(const TemporalMap& map);

// ini/places.ini: one section per place, keys x_m, y_m, yaw_deg (all
// required). ConfigError naming file, section and key; ExpectAllConsumed.
std::vector<PlaceDef> LoadPlaces(const config::IniFile& ini);

}  // namespace evermap::temporal
