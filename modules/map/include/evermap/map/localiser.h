// Localisation on the global level (Dayoub et al. §3): the robot is at the
// node whose reference view is most similar to its current view, the
// similarity being the number of geometrically verified matches
// (view_similarity.h).
//
// Steps (Localiser::Localise):
//  1. Reference views, built once per Localiser: the static (teach) view of
//     every node, or its adaptive long-term view (the LTM features).
//  2. Candidates: with more nodes than shortlist_size and use_shortlist, a
//     probe of the query's descriptors scores every node and only the best
//     shortlist_size nodes are matched in full (view_shortlist.h); otherwise
//     every node is matched in full.
//  3. Verification: EstimateRelativePose (reference = node, query = current
//     view) on each candidate's matches, generator re-seeded per query; the
//     inlier count is the similarity; the yaw is the query's rotation
//     relative to the node's frame.
//  4. The best and the runner-up candidate (ties: lower node id); a best
//     similarity below min_similarity names no node.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "evermap/map/hybrid_map.h"
#include "evermap/map/map_options.h"
#include "evermap/vision/spherical_view.h"

namespace evermap::map {

struct NodeCandidate {
  NodeId node = 0;
  uint32_t similarity = 0;
  std::optional<double> yaw_rad;  // when the pose was accepted
};

struct LocaliseResult {
  std::optional<NodeId> best;  // nullopt: no node reached min_similarity
  uint32_t similarity = 0;     // of the best candidate (also when below the minimum)
  std::optional<double> yaw_rad;
  std::optional<NodeId> runner_up;
  uint32_t runner_up_similarity = 0;
  // Every verified candidate, by descending similarity (ties: node id).
  std::vector<NodeCandidate> candidates;
};

class Localiser {
 public:
  // Copies the reference views out of `map` (it may change afterwards).
  // ConfigError for invalid options.
  Localiser(const HybridMap& map, ViewMode mode, const LocaliseOptions& options,
            const vision::MatchOptions& matching, const vision::RelativePoseOptions& pose);

  // DataError if the query's descriptors cannot be compared with the map's.
  LocaliseResult Localise(const vision::SphericalView& query) const;

  ViewMode mode() const { return mode_; }
  size_t size() const { return ids_.size(); }
  const std::vector<NodeId>& node_ids() const { return ids_; }
  // The reference view of the i-th node (ascending node id).
  const vision::SphericalView& reference(size_t i) const { return views_[i]; }

 private:
  ViewMode mode_;
  LocaliseOptions options_;
  vision::MatchOptions matching_;
  vision::RelativePoseOptions pose_;
  std::vector<NodeId> ids_;
  std::vector<vision::SphericalView> views_;
};

}  // namespace evermap::map
