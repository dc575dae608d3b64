// The node table of the hybrid map: per node, its pose, the static
// reference view (as first recorded, kept for comparison), the adaptive view
// and what each daily update did. Kept apart from the pose graph
// (pose_graph.h), which only holds poses and constraints.
#pragma once

#include <cstdint>
#include <vector>

#include "evermap/core/time.h"
#include "evermap/map/adaptive_view.h"
#include "evermap/map/pose_graph.h"
#include "evermap/vision/spherical_view.h"

namespace evermap::map {

// One applied daily update of one node.
struct DayRecord {
  int64_t day = 0;              // day number (see HybridMap::applied_days)
  Ticks view_time = 0;          // stamp of the day's chosen view
  uint32_t static_matches = 0;  // similarity of that view to the static view
  uint32_t adaptive_matches = 0;  // ... to the LTM before the update
  double yaw_rad = 0.0;         // the view's rotation relative to the node
  uint32_t added = 0;           // features that entered STM
  uint32_t promoted = 0;        // STM -> LTM
  uint32_t forgotten = 0;       // left STM or LTM
  uint32_t ltm_size = 0;        // after the update
  uint32_t stm_size = 0;
  friend bool operator==(const DayRecord&, const DayRecord&) = default;
};

// The day records a node no longer keeps (UpdateOptions::history_days):
// how many were folded, which days they spanned and the totals of their
// summable counters (sizes, yaw and stamps are per-day values and are
// dropped). All zero when nothing was folded.
struct FoldedDays {
  uint64_t days = 0;      // records folded
  int64_t first_day = 0;  // their first and last day number
  int64_t last_day = 0;
  uint64_t static_matches = 0;  // sums of the DayRecord fields
  uint64_t adaptive_matches = 0;
  uint64_t added = 0;
  uint64_t promoted = 0;
  uint64_t forgotten = 0;

  // Adds `record` (first_day / last_day widen to include its day).
  void Fold(const DayRecord& record);
  friend bool operator==(const FoldedDays&, const FoldedDays&) = default;
};

struct MapNode {
  NodeId id = 0;
  Ticks created = 0;                   // stamp of the teach panorama
  vision::SphericalView static_view;   // the teach view, never changed
  AdaptiveView adaptive;               // memory-managed view
  std::vector<DayRecord> days;         // ascending by day, the latest history_days
  FoldedDays folded;                   // the records before `days`
  friend bool operator==(const MapNode&, const MapNode&) = default;
};

}  // namespace evermap::map
