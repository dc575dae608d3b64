// Spectral feature place files (`*.evpl`): a FeaturePlaceMap in the evermap
// container (core/container.h, kind "EVPL", checksummed chunks, end chunk).
// The file keeps everything: the observation times and every feature's
// stored timeline (so building can resume and the models can be refitted
// with other options, losslessly) and, once fitted, the models of every
// order 0..max_order (so prediction needs no refit after loading).
//
// Layout, version 1 (little-endian, byte_io encodings):
//   chunk "OPTS" (once): the model options
//       VarU64 max_order, spectral candidate options
//       (spectral::WriteCandidateOptions: f64 base_period_s, VarU64
//       harmonics, F64Vector extra periods = empty), f64 min_span_periods,
//       Bool absent_before_joining, VarU64 max_features,
//       f64 prune_single_after_days, VarU64 merge_hamming, f64 merge_angle_rad
//   chunk "PLAC" (one per place, names unique):
//       String name, Pose2D (f64 x, y, yaw),
//       VarU64 E observations; if E > 0: I64 first stamp (ticks), then
//         E − 1 × VarU64 stamp deltas (each ≥ 1: strictly increasing),
//       VarU64 N features (≤ max_features), VarU64 D descriptor bytes (1..256),
//       N × (f64[3] unit bearing, f64 u, f64 v, VarU64 joined (< E),
//            ceil((E − joined) / 8) bytes of visibility bits, bit k (LSB
//            first) = seen at observation joined + k; bit 0 set (a feature
//            joins seen), unused high bits 0),
//       N × D descriptor bytes,
//       Bool fitted; if fitted: (max_order + 1) × spectral::SpectralArray,
//         order k first, each with N states, t0 = the first observation,
//         the OPTS candidates and at most k components per state.
//   chunk "IMAG" (optional, at most one per place, after the places): the
//       place's last image (place_image.h), for drawing predictions on it.
//       Readers that do not need images skip these chunks, and files
//       without them load with no images, so adding them kept version 1.
// Loading validates every field into a temporary map before returning it;
// corruption of any kind (truncation, a flipped byte, wrong magic, kind or
// version, inconsistent counts) is a DataError naming the file. Saving is
// atomic (core/atomic_file.h): a failed save leaves the old file intact.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "evermap/temporal/feature_place_map.h"
#include "evermap/temporal/place_image.h"

namespace evermap::temporal {

inline constexpr uint32_t kFeaturePlaceFileVersion = 1;

// IoError on failure.
void SaveFeaturePlaceMap(const FeaturePlaceMap& map, const std::string& path);
// IoError if unreadable, DataError naming the file, chunk and offset if
// corrupt. The runtime options of the result are the defaults (set them with
// SetRuntimeOptions); the model options are the file's.
FeaturePlaceMap LoadFeaturePlaceMap(const std::string& path);
// The same from bytes (`source` names them in messages).
FeaturePlaceMap ParseFeaturePlaceMap(std::vector<uint8_t> bytes, const std::string& source);
std::vector<uint8_t> SerializeFeaturePlaceMap(const FeaturePlaceMap& map);

// A map with the last image of (some of) its places.
struct FeaturePlaceFile {
  FeaturePlaceMap map;
  std::vector<PlaceImage> images;  // each of a place of `map`, at most one per place
  // The image of place `name`, or nullptr.
  const PlaceImage* ImageOf(const std::string& name) const;
};

// As above, with the images as "IMAG" chunks. UsageError for an image of
// no place of the map, a second image of a place, or one failing Check().
std::vector<uint8_t> SerializeFeaturePlaceFile(const FeaturePlaceMap& map, const std::vector<PlaceImage>& images);
void SaveFeaturePlaceFile(const FeaturePlaceMap& map, const std::vector<PlaceImage>& images,
                          const std::string& path);
// The map and its images, every chunk validated (an image of an unknown
// place or a second image of a place is a DataError naming the file).
FeaturePlaceFile LoadFeaturePlaceFile(const std::string& path);
FeaturePlaceFile ParseFeaturePlaceFile(std::vector<uint8_t> bytes, const std::string& source);

}  // namespace evermap::temporal
