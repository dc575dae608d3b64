#include "evermap/temporal/spectral_octree.h"

#include <algorithm>
#include <cmath>

namespace evermap::temporal {

SpectralNode* SpectralOcTree::Touch(const octomap::OcTreeKey& key) {
  if (root == nullptr) {
    root = new SpectralNode();
    ++tree_size;
  }
  SpectralNode* node = root;
  for (int depth = 0; depth < static_cast<int>(tree_depth); ++depth) {
    const unsigned pos = octomap::computeChildIdx(key, static_cast<int>(tree_depth) - 1 - depth);
    node = nodeChildExists(node, pos) ? getNodeChild(node, pos) : createNodeChild(node, pos);
  }
  return node;
}

uint32_t SpectralOcTree::CellAt(const octomap::OcTreeKey& key) const {
  const SpectralNode* node = root;
  for (int depth = 0; node != nullptr && depth < static_cast<int>(tree_depth); ++depth) {
    const unsigned pos = octomap::computeChildIdx(key, static_cast<int>(tree_depth) - 1 - depth);
    node = nodeChildExists(node, pos) ? getNodeChild(node, pos) : nullptr;
  }
  return node != nullptr ? node->cell() : kNoCell;
}

size_t KeySet::Slot(uint64_t key) const {
  return static_cast<size_t>((key * 0x9E3779B97F4A7C15ull) >> 20) & mask_;
}

void KeySet::Grow() {
  const size_t size = table_.empty() ? 1024 : table_.size() * 2;
  table_.assign(size, 0);
  mask_ = size - 1;
  for (uint64_t k : keys_) {
    size_t i = Slot(k);
    while (table_[i] != 0) i = (i + 1) & mask_;
    table_[i] = k + 1;
  }
}

bool KeySet::Insert(uint64_t key) {
  if ((keys_.size() + 1) * 2 > table_.size()) Grow();
  size_t i = Slot(key);
  while (table_[i] != 0) {
    if (table_[i] == key + 1) return false;
    i = (i + 1) & mask_;
  }
  table_[i] = key + 1;
  keys_.push_back(key);
  return true;
}

bool KeySet::Contains(uint64_t key) const {
  if (table_.empty()) return false;
  size_t i = Slot(key);
  while (table_[i] != 0) {
    if (table_[i] == key + 1) return true;
    i = (i + 1) & mask_;
  }
  return false;
}

void KeySet::Clear() {
  if (keys_.size() * 8 < table_.size()) {
    // Every entry belongs to keys_, so clearing each key's probe run from its
    // home slot to the next empty slot empties the table.
    for (uint64_t k : keys_) {
      for (size_t i = Slot(k); table_[i] != 0; i = (i + 1) & mask_) table_[i] = 0;
    }
  } else {
    std::fill(table_.begin(), table_.end(), 0);
  }
  keys_.clear();
}

void CastScan(const SpectralOcTree& tree, const Eigen::Vector3f& origin,
              std::span<const Eigen::Vector3f> points, const CastLimits& limits, ScanCells& out) {
  out.Clear();
  KeySet cut_ends;  // rays cut at max range (their end cell is free)
  const double min2 = limits.min_range_m * limits.min_range_m;
  const double max_r = limits.max_range_m;
  octomap::OcTreeKey key;
  for (const Eigen::Vector3f& p : points) {
    if (!p.allFinite()) continue;
    const Eigen::Vector3d d = (p - origin).cast<double>();
    const double r2 = d.squaredNorm();
    if (r2 < min2) continue;
    if (r2 <= max_r * max_r) {
      if (tree.coordToKeyChecked(p.x(), p.y(), p.z(), key)) out.occupied.Insert(PackKey(key));
    } else {
      const Eigen::Vector3d e = origin.cast<double>() + d * (max_r / std::sqrt(r2));
      if (tree.coordToKeyChecked(e.x(), e.y(), e.z(), key)) cut_ends.Insert(PackKey(key));
    }
  }
  const octomap::point3d o(origin.x(), origin.y(), origin.z());
  octomap::KeyRay ray;
  auto cast = [&](uint64_t end, bool end_free) {
    const octomap::OcTreeKey k = UnpackKey(end);
    const octomap::point3d target = tree.keyToCoord(k);
    if (end_free && !out.occupied.Contains(end)) out.free.Insert(end);
    if (!tree.computeRayKeys(o, target, ray)) return;
    for (const octomap::OcTreeKey& c : ray) {
      const uint64_t packed = PackKey(c);
      if (!out.occupied.Contains(packed)) out.free.Insert(packed);
    }
  };
  // `occupied` is complete here and does not change below.
  for (uint64_t end : out.occupied.keys()) cast(end, false);
  for (uint64_t end : cut_ends.keys()) cast(end, true);
}

}  // namespace evermap::temporal
