// The daily update (daily_update.h) fed one keyframe at a time, for live
// operation: a day's update is applied when the stream crosses the day
// boundary, and the result is the map ApplyDailyUpdate gives on the same
// keyframes, with bounded memory and the localisation spread over the day.
//
// Steps (DailyUpdateStream::Add / Close):
//  1. A keyframe's day is DayNumber(stamp, update.day_boundary_h): the
//     observation's own stamp, so a replayed or accelerated stream crosses
//     days as its stamps do. The first keyframe of a later day than the open
//     one closes the open day first (step 4).
//  2. The keyframe is localised against the adaptive (LTM) views of the map
//     as it is now: the views ApplyDailyUpdate localises the day against
//     (its step 2), since the map changes only when a day closes. The result
//     is returned (the caller reports it).
//  3. Of the open day's keyframes only those ApplyDailyUpdate can use are
//     kept: per node, its views_per_node best candidates (views naming the
//     node with a yaw and >= min_matches; most similar first, ties: the
//     earlier stamp, then the earlier arrival - ApplyDailyUpdate's order),
//     and the day's first keyframe while nothing else is kept (a day in which
//     nothing localised is still applied, with no node updated, as
//     ApplyDailyUpdate applies it). At most nodes * views_per_node + 1
//     keyframes are held.
//  4. Close: ApplyDailyUpdate on the kept keyframes (in stamp order). It
//     reads only each node's top views_per_node candidates and localisation
//     is deterministic per query, so the map is the one ApplyDailyUpdate
//     gives on all the day's keyframes. In the DayUpdate returned, views,
//     localised and NodeUpdate::candidates count all the day's keyframes,
//     and NodeUpdate::keyframe is the view's arrival index within its day.
// A day already in HybridMap::applied_days is not collected: closing it
// reports it skipped (views counted), as ApplyDailyUpdate does. A keyframe
// of a day before the open one (it arrived after its day had closed) is
// localised and counted as late, and takes no part in any update.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "evermap/map/daily_update.h"
#include "evermap/map/hybrid_map.h"
#include "evermap/map/keyframe.h"
#include "evermap/map/localiser.h"
#include "evermap/map/map_options.h"

namespace evermap::map {

class DailyUpdateStream {
 public:
  // `map` is updated in place each time a day closes; it must outlive the
  // stream and change only through it. ConfigError for invalid options.
  DailyUpdateStream(HybridMap& map, const PipelineOptions& options);

  struct Added {
    std::optional<DayUpdate> closed;  // the day this keyframe's later day closed first
    LocaliseResult localised;         // against the adaptive views, after `closed`
    int64_t day = 0;                  // the keyframe's day
    bool late = false;                // of a day already closed: not used
  };
  // DataError if the keyframe's view cannot be compared with the map's
  // (camera, detector, descriptors); the map is then unchanged. After an
  // exception from Add or Close the stream is not to be used again.
  Added Add(Keyframe keyframe);

  // Closes the open day (the end of the stream): its DayUpdate, or nullopt
  // when no day is open. The next keyframe opens a new day.
  std::optional<DayUpdate> Close();

  std::optional<int64_t> open_day() const { return open_day_; }
  size_t kept() const;                     // keyframes held for the open day
  uint64_t late() const { return late_; }  // over the stream's life

 private:
  struct Held {
    uint32_t similarity = 0;
    uint32_t arrival = 0;  // index within the day
    Keyframe keyframe;
  };
  void Open(int64_t day);

  HybridMap& map_;
  PipelineOptions options_;
  Localiser localiser_;  // adaptive views of map_ as it is
  std::optional<int64_t> open_day_;
  bool skipping_ = false;  // the open day was applied before
  uint32_t views_ = 0;
  uint32_t localised_ = 0;
  std::map<NodeId, uint32_t> candidates_;
  std::map<NodeId, std::vector<Held>> best_;  // per node, best first, <= views_per_node
  std::optional<Held> first_;                 // the day's first keyframe
  uint64_t late_ = 0;
};

}  // namespace evermap::map
