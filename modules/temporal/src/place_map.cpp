#include "evermap/temporal/place_map.h"

#include <cmath>

#include <algorithm>
#include <numeric>

#include "evermap/core/error.h"
#include "evermap/temporal/spectral_octree.h"

namespace evermap::temporal {

int NearestPlaceWithin(std::span<const PlaceDef> places, const Pose2D& odometry, double radius_m) {
  int best = -1;
  double best_d = radius_m;
  for (size_t i = 0; i < places.size(); ++i) {
    const double d = std::hypot(odometry.x - places[i].pose.x, odometry.y - places[i].pose.y);
    if (d <= best_d) {
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}


PlaceMap::PlaceMap(PlaceDef def, double resolution_m)
    : def_(std::move(def)), tree_(std::make_unique<SpectralOcTree>(resolution_m)) {}
PlaceMap::~PlaceMap() = default;
PlaceMap::PlaceMap(PlaceMap&&) noexcept = default;
PlaceMap& PlaceMap::operator=(PlaceMap&&) noexcept = default;

size_t PlaceMap::OctreeBytes() const { return tree_->memoryUsage(); }

void PlaceMap::PredictAll(double t_s, int order, std::span<float> out) const {
  if (out.size() != cells_.size()) throw UsageError("PlaceMap::PredictAll: output size mismatch");
  if (order >= max_order_) {
    cells_.PredictAll(t_s, out);
    return;
  }
  std::vector<uint32_t> all(cells_.size());
  std::iota(all.begin(), all.end(), 0u);
  PredictCells(t_s, order, all, out);
}

std::vector<float> PlaceMap::PredictAll(double t_s, int order) const {
  std::vector<float> out(cells_.size());
  PredictAll(t_s, order, out);
  return out;
}

void PlaceMap::PredictCells(double t_s, int order, std::span<const uint32_t> cells,
                            std::span<float> out) const {
  const spectral::CandidateSet& cand = cells_.candidates();
  std::vector<double> cs(cand.size()), sn(cand.size());
  cand.Phasors(t_s - cells_.t0_s(), cs.data(), sn.data());
  for (size_t i = 0; i < cells.size(); ++i) {
    double p = cells_.Gain(cells[i]);
    if (order > 0) {
      const std::vector<spectral::IndexedComponent> comps = cells_.ComponentsOf(cells[i]);
      const size_t n = std::min(comps.size(), static_cast<size_t>(order));
      for (size_t k = 0; k < n; ++k) p += comps[k].re * cs[comps[k].candidate] + comps[k].im * sn[comps[k].candidate];
    }
    out[i] = static_cast<float>(spectral::Clamp01(p));
  }
}

double PlaceMap::DominantPeriod(uint32_t cell) const {
  const auto comps = cells_.ComponentsOf(cell);
  return comps.empty() ? 0.0 : cells_.candidates().periods_s()[comps.front().candidate];
}

double PlaceMap::resolution_m() const { return tree_->getResolution(); }

uint16_t PlaceMap::AxisKey(double coord_m) const { return tree_->coordToKey(coord_m); }

void PlaceMap::ForEachCell(const std::function<void(const CellView&)>& visit) const {
  CellView v;
  for (auto it = tree_->begin_leafs(), end = tree_->end_leafs(); it != end; ++it) {
    const octomap::OcTreeKey k = it.getKey();
    const octomap::point3d c = it.getCoordinate();
    v.index = it->cell();
    v.key = {k[0], k[1], k[2]};
    v.centre_m = Eigen::Vector3f(c.x(), c.y(), c.z());
    visit(v);
  }
}

std::vector<uint64_t> PlaceMap::CellKeys() const {
  std::vector<uint64_t> keys(cells_.size(), 0);
  for (auto it = tree_->begin_leafs(), end = tree_->end_leafs(); it != end; ++it) {
    const uint32_t c = it->cell();
    if (c < keys.size()) keys[c] = PackKey(it.getKey());
  }
  return keys;
}

PlaceMapBuilder::PlaceMapBuilder(PlaceDef def, const OctreeOptions& options)
    : def_(std::move(def)), options_(options),
      tree_(std::make_unique<SpectralOcTree>(options.resolution_m)),
      cells_(0, options.Spectral()),
      scratch_(std::make_unique<ScanCells>()) {}
PlaceMapBuilder::~PlaceMapBuilder() = default;
PlaceMapBuilder::PlaceMapBuilder(PlaceMapBuilder&&) noexcept = default;
PlaceMapBuilder& PlaceMapBuilder::operator=(PlaceMapBuilder&&) noexcept = default;

void PlaceMapBuilder::Insert(Ticks stamp, const Eigen::Vector3f& origin,
                             std::span<const Eigen::Vector3f> points, bool registered) {
  if (fed_ && stamp < *fed_) {
    throw DataError("place " + def_.name + ": an observation at " + FormatIsoUtc(stamp) +
                    " arrived after one at " + FormatIsoUtc(*fed_) + " and more than " +
                    std::to_string(kReorderFrames) + " others: observations may be out of time order by at most " +
                    std::to_string(kReorderFrames) + " frames");
  }
  CastScan(*tree_, origin, points, {options_.min_range_m, options_.max_range_m}, *scratch_);
  if (stats_.frames == 0) stats_.first = stamp;
  stats_.first = std::min(stats_.first, stamp);
  stats_.last = std::max(stats_.last, stamp);
  ++stats_.frames;
  if (registered) ++stats_.registered;
  PendingFrame frame{stamp, {}};
  frame.samples.reserve(scratch_->occupied.keys().size() + scratch_->free.keys().size());
  auto mark = [&](uint64_t packed, uint32_t occupied) {
    SpectralNode* node = tree_->Touch(UnpackKey(packed));
    if (node->cell() == kNoCell) {
      if (keys_.size() >= 0x7FFFFFFFu) throw DataError("place " + def_.name + ": more than 2^31 cells");
      node->set_cell(static_cast<uint32_t>(keys_.size()));
      keys_.push_back(packed);
    }
    frame.samples.push_back(node->cell() << 1 | occupied);
  };
  for (uint64_t k : scratch_->occupied.keys()) mark(k, 1);
  for (uint64_t k : scratch_->free.keys()) mark(k, 0);
  stats_.samples += scratch_->occupied.keys().size() + scratch_->free.keys().size();
  stats_.occupied_samples += scratch_->occupied.keys().size();
  // Stamp order, equal stamps in arrival order (as a stable sort would).
  const auto at = std::upper_bound(pending_.begin(), pending_.end(), stamp,
                                   [](Ticks t, const PendingFrame& f) { return t < f.stamp; });
  pending_.insert(at, std::move(frame));
  if (pending_.size() > kReorderFrames) {
    Feed(cells_, pending_.front());
    fed_ = pending_.front().stamp;
    pending_.pop_front();
  }
}

void PlaceMapBuilder::Feed(spectral::SpectralArrayBuilder& cells, const PendingFrame& frame) const {
  if (cells.size() < keys_.size()) cells.AddStates(keys_.size() - cells.size());
  std::vector<spectral::StateValue> batch;
  batch.reserve(frame.samples.size());
  for (uint32_t s : frame.samples) batch.push_back({s >> 1, static_cast<double>(s & 1)});
  cells.Add(ToUnixSeconds(frame.stamp), batch);
}

size_t PlaceMapBuilder::MemoryBytes() const {
  size_t pending = 0;
  for (const PendingFrame& f : pending_) pending += sizeof(f) + f.samples.capacity() * sizeof(uint32_t);
  return cells_.MemoryBytes() + keys_.capacity() * sizeof(uint64_t) + pending;
}

PlaceMap PlaceMapBuilder::Finish() const {
  PlaceMap map(def_, options_.resolution_m);
  map.reference_ = reference_;
  map.stats_ = stats_;
  map.max_order_ = options_.max_order;
  // Final numbering: key order, so a file lists the keys sorted.
  const size_t n = keys_.size();
  std::vector<uint32_t> by_key(n);
  std::iota(by_key.begin(), by_key.end(), 0u);
  std::sort(by_key.begin(), by_key.end(), [&](uint32_t a, uint32_t b) { return keys_[a] < keys_[b]; });
  std::vector<uint32_t> final_index(n);
  for (size_t i = 0; i < n; ++i) final_index[by_key[i]] = static_cast<uint32_t>(i);
  for (size_t i = 0; i < n; ++i) map.tree_->Touch(UnpackKey(keys_[by_key[i]]))->set_cell(static_cast<uint32_t>(i));

  // The streamed sums plus the observations still held for reordering (on a
  // copy: the builder keeps accepting observations).
  spectral::SpectralArrayBuilder cells = cells_;
  for (const PendingFrame& f : pending_) Feed(cells, f);
  if (cells.size() < n) cells.AddStates(n - cells.size());
  map.cells_ = cells.Finish(options_.max_order).Renumbered(final_index);
  return map;
}

}  // namespace evermap::temporal
