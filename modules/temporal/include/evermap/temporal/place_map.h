// The temporal occupancy map of one place: a spectral octree in the place
// frame, the cells' FreMEn models and the reference cloud new observations
// are registered to.
//
// Building (PlaceMapBuilder): every observation is ray cast (CastScan) and
// each marked cell gets a sample at the observation time: 1 occupied,
// 0 free. Finish() numbers the cells in key order and fits every cell with
// spectral::SpectralArrayBuilder (the non-uniform FreMEn model over the
// actual observation times, gaps left out) up to max_order components.
// Because the components of a cell are kept by decreasing magnitude, the
// order-k model is the first k components of the stored model, so orders
// 0..max_order are all available from one array.
//
// Memory bound (the year-long soak, bench/soak_year.cpp): the builder does
// not keep the samples. Each observation is streamed into one
// SpectralArrayBuilder (cells numbered as they are discovered, renumbered
// in key order by Finish), which holds per cell a constant-size state or,
// for a cell that changed, its spectral sums (8 + 32 C bytes, C = the
// candidate periods); so the memory is bounded by the number of cells, not
// by the number of samples, apart from what the exact backfill of a cell's
// first change needs: 8 bytes per observation time and 12 bytes per gap in
// the observations of a cell that has not changed yet (spectral_array.h).
// (Before, every sample was kept until Finish: 4 bytes each, ~76 KB a day
// in the soak's room, 27 MB a year.)
// Observations may arrive out of time order (a rawlog interleaves sensors):
// up to kReorderFrames of them are held and fed in stamp order (equal
// stamps in arrival order), which gives exactly the model a full sort
// would; an observation older than one already fed (more than
// kReorderFrames frames late) is a DataError naming the place and both
// times. (Before, any order was sorted at Finish.)
//
// Readers outside the module (the exports) see the cells through
// ForEachCell / AxisKey / resolution_m, never through OctoMap: tree() is for
// the module's own ray casting and map file codec, and OctoMap's headers
// stay out of this one (include spectral_octree.h to use tree()).
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "evermap/core/time.h"
#include "evermap/spectral/spectral_array.h"
#include "evermap/temporal/frame.h"
#include "evermap/temporal/cell_index.h"
#include "evermap/temporal/temporal_options.h"

namespace evermap::temporal {

class SpectralOcTree;
struct ScanCells;

struct PlaceDef {
  std::string name;
  Pose2D pose;  // the place frame in the odometry/world frame
};

// Index of the place nearest to `odometry` within radius_m (floor
// distance), or -1; on a tie the later place. Both modalities assign frames
// to places with it.
int NearestPlaceWithin(std::span<const PlaceDef> places, const Pose2D& odometry, double radius_m);

// An OctoMap key of a full-depth cell: 16 bits per axis (spectral_octree.h).
struct CellKey {
  uint16_t x = 0, y = 0, z = 0;
};

// One cell of a place's octree as readers outside the module see it.
struct CellView {
  uint32_t index = kNoCell;  // into cells() and PredictAll's output
  CellKey key;
  Eigen::Vector3f centre_m;  // cell centre in the place frame
};

struct PlaceStats {
  uint64_t frames = 0;         // observations inserted
  uint64_t registered = 0;     // of them aligned by ICP (the rest: odometry)
  uint64_t samples = 0;        // cell samples (occupied or free)
  uint64_t occupied_samples = 0;
  Ticks first = 0, last = 0;
};

class PlaceMap {
 public:
  PlaceMap(PlaceDef def, double resolution_m);
  ~PlaceMap();
  PlaceMap(PlaceMap&&) noexcept;
  PlaceMap& operator=(PlaceMap&&) noexcept;

  const PlaceDef& def() const { return def_; }
  const std::string& name() const { return def_.name; }
  // The octree itself: for the temporal module's ray casting and codec.
  const SpectralOcTree& tree() const { return *tree_; }
  SpectralOcTree& tree() { return *tree_; }
  const spectral::SpectralArray& cells() const { return cells_; }
  const Cloud& reference_cloud() const { return reference_; }
  const PlaceStats& stats() const { return stats_; }
  size_t cell_count() const { return cells_.size(); }
  int max_order() const { return max_order_; }

  // p(t) of every cell (by cell index) with the first `order` components;
  // order >= max_order() uses them all. out.size() must be cell_count().
  void PredictAll(double t_s, int order, std::span<float> out) const;
  std::vector<float> PredictAll(double t_s, int order) const;
  // p(t) of some cells (faster than PredictAll for few cells).
  void PredictCells(double t_s, int order, std::span<const uint32_t> cells, std::span<float> out) const;
  // Period of the strongest component of a cell, 0 for a static cell.
  double DominantPeriod(uint32_t cell) const;
  // Edge length of a cell.
  double resolution_m() const;
  // The key of a coordinate (metres, place frame) along any one axis, as
  // OctoMap computes it (no range check: coordinates beyond the key range
  // wrap, as OctoMap's coordToKey does).
  uint16_t AxisKey(double coord_m) const;
  // Every cell of the octree, in OctoMap's leaf order (fixed for a given
  // map, so exports are deterministic).
  void ForEachCell(const std::function<void(const CellView&)>& visit) const;
  // Packed key of every cell, by index (increasing: cells are numbered in key order).
  std::vector<uint64_t> CellKeys() const;

  // Memory held: octree nodes (OctoMap's count) and the spectral array.
  size_t OctreeBytes() const;
  size_t SpectralBytes() const { return cells_.MemoryBytes(); }

 private:
  friend class PlaceMapBuilder;
  friend struct PlaceMapCodec;
  PlaceDef def_;
  std::unique_ptr<SpectralOcTree> tree_;
  spectral::SpectralArray cells_;
  Cloud reference_;
  PlaceStats stats_;
  int max_order_ = 0;
};

class PlaceMapBuilder {
 public:
  // Observations held for reordering before they are fitted (see above).
  static constexpr size_t kReorderFrames = 64;

  PlaceMapBuilder(PlaceDef def, const OctreeOptions& options);
  ~PlaceMapBuilder();
  PlaceMapBuilder(PlaceMapBuilder&&) noexcept;
  PlaceMapBuilder& operator=(PlaceMapBuilder&&) noexcept;

  const PlaceDef& def() const { return def_; }
  const OctreeOptions& options() const { return options_; }
  const SpectralOcTree& tree() const { return *tree_; }
  size_t cell_count() const { return keys_.size(); }
  bool has_reference() const { return !reference_.empty(); }
  const Cloud& reference_cloud() const { return reference_; }
  void SetReference(Cloud reference) { reference_ = std::move(reference); }

  // Ray casts one observation (origin and points in the place frame) taken
  // at `stamp` and records a sample for every cell it marks. DataError
  // (nothing changed) if `stamp` is earlier than an observation already fed
  // to the models (more than kReorderFrames observations late).
  void Insert(Ticks stamp, const Eigen::Vector3f& origin, std::span<const Eigen::Vector3f> points,
              bool registered = false);
  // Fits the cell models. DataError if there are more than 2^31 cells.
  PlaceMap Finish() const;

  // Bytes held for the models: the streamed sums, the cell keys and the
  // observations waiting to be reordered (not the octree).
  size_t MemoryBytes() const;

 private:
  struct PendingFrame {
    Ticks stamp;
    std::vector<uint32_t> samples;  // provisional index << 1 | occupied
  };
  // Feeds one observation into `cells` (grown to every known cell first).
  void Feed(spectral::SpectralArrayBuilder& cells, const PendingFrame& frame) const;
  PlaceDef def_;
  OctreeOptions options_;
  std::unique_ptr<SpectralOcTree> tree_;
  std::vector<uint64_t> keys_;         // packed key by provisional index
  spectral::SpectralArrayBuilder cells_;  // by provisional index
  std::deque<PendingFrame> pending_;   // ascending stamp, at most kReorderFrames
  std::optional<Ticks> fed_;           // stamp of the latest observation in cells_
  std::unique_ptr<ScanCells> scratch_;
  Cloud reference_;
  PlaceStats stats_;
};

}  // namespace evermap::temporal
