// The spectral occupancy octree (Krajník et al., "Spectral analysis for
// long-term robotic mapping", §IV-A): an OctoMap octree whose leaves are
// cells with a FreMEn model of their occupancy over time.
//
// Storage: a leaf (SpectralNode) is an OctoMap data node whose 4-byte value
// is the cell's index into a struct-of-arrays spectral::SpectralArray (kept
// by PlaceMap) instead of OctoMap's float log-odds, so the node is exactly
// as large as a standard OcTreeNode. The array holds a 2-byte gain for every
// cell and components only for cells that changed, so a static cell costs
// 2 bytes beyond the octree node. The tree is never pruned: indices are
// unique, so siblings never merge.
//
// Ray casting (CastScan), per observation:
//   1. every return within [min_range, max_range] marks its endpoint cell
//      occupied; a longer return is cut at max_range and marks nothing;
//   2. one ray per distinct endpoint cell (to the cell centre, or to the cut
//      point) marks the cells it crosses free (OctoMap's computeRayKeys),
//      except cells occupied in the same observation (occupied wins);
//   3. every other cell is unknown at that time: it gets no sample, a gap in
//      its timeline, never a 0.
// Casting to distinct endpoint cells rather than to every point keeps a
// 320×240 cloud at a few thousand rays at 10 cm.
#pragma once

#include <octomap/AbstractOcTree.h>
#include <octomap/OcTreeBaseImpl.h>
#include <octomap/OcTreeDataNode.h>

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "evermap/temporal/cell_index.h"

namespace evermap::temporal {

class SpectralNode : public octomap::OcTreeDataNode<uint32_t> {
 public:
  SpectralNode() : octomap::OcTreeDataNode<uint32_t>(kNoCell) {}
  uint32_t cell() const { return value; }
  void set_cell(uint32_t c) { value = c; }
};

// 16-bit-per-axis OctoMap keys packed as x | y << 16 | z << 32.
inline uint64_t PackKey(const octomap::OcTreeKey& k) {
  return uint64_t{k[0]} | uint64_t{k[1]} << 16 | uint64_t{k[2]} << 32;
}
inline octomap::OcTreeKey UnpackKey(uint64_t p) {
  return octomap::OcTreeKey(static_cast<uint16_t>(p), static_cast<uint16_t>(p >> 16),
                            static_cast<uint16_t>(p >> 32));
}

class SpectralOcTree : public octomap::OcTreeBaseImpl<SpectralNode, octomap::AbstractOcTree> {
 public:
  explicit SpectralOcTree(double resolution_m)
      : octomap::OcTreeBaseImpl<SpectralNode, octomap::AbstractOcTree>(resolution_m) {}
  SpectralOcTree* create() const override { return new SpectralOcTree(resolution); }
  std::string getTreeType() const override { return "SpectralOcTree"; }

  // The leaf at `key` at full depth, created (with kNoCell) if missing.
  SpectralNode* Touch(const octomap::OcTreeKey& key);
  // The cell index at `key`, or kNoCell.
  uint32_t CellAt(const octomap::OcTreeKey& key) const;
};

// A set of packed keys with insertion order (open addressing; Clear() costs
// only the inserted entries, so one set serves many scans).
class KeySet {
 public:
  // True if `key` was not in the set.
  bool Insert(uint64_t key);
  bool Contains(uint64_t key) const;
  void Clear();
  const std::vector<uint64_t>& keys() const { return keys_; }

 private:
  size_t Slot(uint64_t key) const;
  void Grow();
  std::vector<uint64_t> table_;  // key + 1, 0 = empty
  std::vector<uint64_t> keys_;
  size_t mask_ = 0;
};

// The cells one observation marks (packed keys, each once).
struct ScanCells {
  KeySet occupied;
  KeySet free;  // never also in occupied
  void Clear() {
    occupied.Clear();
    free.Clear();
  }
};

struct CastLimits {
  double min_range_m = 0.1;
  double max_range_m = 5.0;
};

// Steps 1 and 2 above for points and origin in the tree's frame. Points
// outside the tree's key range are dropped. Reuses `out` (cleared first).
void CastScan(const SpectralOcTree& geometry, const Eigen::Vector3f& origin,
              std::span<const Eigen::Vector3f> points, const CastLimits& limits, ScanCells& out);

}  // namespace evermap::temporal
