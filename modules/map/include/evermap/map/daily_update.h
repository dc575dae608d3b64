// The daily update ("sleep", Dayoub et al. §3 temporal calibration and §4):
// once per day the memory of every visited node is updated with the day's
// best view of it.
//
// Steps (ApplyDailyUpdate), for each day in the keyframes (ascending):
//  1. Days: day number floor((t - day_boundary_h) / 24 h), UTC. A day already
//     in HybridMap::applied_days is skipped (a no-op, reported as skipped):
//     re-running a day never counts it twice.
//  2. Localisation of every keyframe of the day against the adaptive (LTM)
//     reference views as they were before the day (localiser.h).
//  3. Per node, the day's view with the most matches to the node's
//     reference view is chosen, if it has at least min_matches. With
//     views_per_node = K > 1 the next K - 1 views of that node (by matches,
//     each >= min_matches) are used as well, for detections only (step 5).
//  4. Transfer into the node frame with the estimated yaw (view_transfer.h).
//  5. Which stored features each transferred feature is: descriptor matching
//     against the LTM features and, separately, the STM features (an LTM
//     match wins), then geometric verification of all those
//     correspondences together with EstimateRelativePose (planar model,
//     match_inlier_threshold): inliers carry the stored identity, every other
//     day feature is new. The other views of step 3 go through the same
//     matching; the stored identities they match are detected as well (a
//     feature seen from anywhere near the node is rehearsed), but only the
//     chosen view brings new features.
//  6. AdaptiveView::ApplyDay (the memory update), a DayRecord per updated
//     node (similarity of the chosen view to the static view and to the LTM
//     before the update, yaw, added / promoted / forgotten, sizes), and the
//     day is added to applied_days.
//  7. Retention: every node keeps its latest history_days day records; the
//     older ones are folded into MapNode::folded (node.h).
// The map is changed only when the whole update succeeded.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "evermap/map/hybrid_map.h"
#include "evermap/map/keyframe.h"
#include "evermap/map/map_options.h"

namespace evermap::map {

// The day number of `t` for days starting at day_boundary_h (UTC).
int64_t DayNumber(Ticks t, double day_boundary_h);

// Step 7: every node keeps its latest `keep` day records, the older ones
// are folded into MapNode::folded (oldest first). A record of a day older
// than the folded ones (a late update of a skipped day) is folded too, so the
// folded days always precede the kept records (HybridMap::Validate).
void FoldDayRecords(HybridMap& map, size_t keep);

struct NodeUpdate {
  NodeId node = 0;
  size_t keyframe = 0;          // index into the keyframes given
  uint32_t candidates = 0;      // the day's views localised to this node (>= min_matches)
  uint32_t views_used = 1;      // of those, how many gave detections (views_per_node)
  uint32_t matched_stored = 0;  // stored features detected in those views
  DayRecord record;
};

struct DayUpdate {
  int64_t day = 0;
  bool skipped = false;           // already applied: nothing changed
  uint32_t views = 0;             // keyframes of the day
  uint32_t localised = 0;         // ... that named a node
  std::vector<NodeUpdate> nodes;  // updated nodes, ascending id
};

struct UpdateResult {
  std::vector<DayUpdate> days;  // ascending day
};

// DataError if keyframe views cannot be compared with the map's (camera,
// detector, descriptors); ConfigError for invalid options. On any error the
// map is unchanged.
UpdateResult ApplyDailyUpdate(HybridMap& map, std::span<const Keyframe> keyframes,
                              const PipelineOptions& options);

}  // namespace evermap::map
