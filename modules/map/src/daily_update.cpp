#include "evermap/map/daily_update.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "evermap/core/error.h"
#include "evermap/core/options.h"
#include "evermap/map/localiser.h"
#include "evermap/map/view_similarity.h"
#include "evermap/map/view_transfer.h"

namespace evermap::map {

namespace {

constexpr Ticks kTicksPerHour = Ticks{36'000'000'000};
constexpr Ticks kTicksPerDay = 24 * kTicksPerHour;

// Which stored identity each row of `day` (in the node frame) is (step 5).
std::vector<std::optional<memory::FeatureId>> MatchStored(const AdaptiveView& adaptive,
                                                          const vision::SphericalView& day,
                                                          const PipelineOptions& o) {
  std::vector<std::optional<memory::FeatureId>> out(day.size());
  if (day.empty() || adaptive.features().empty()) return out;
  const std::vector<memory::FeatureId>& ids = adaptive.ids();
  auto row_of = [&](memory::FeatureId id) {
    return static_cast<uint32_t>(std::lower_bound(ids.begin(), ids.end(), id) - ids.begin());
  };
  // Best stored row per day row: LTM first, then STM for rows still free.
  std::vector<std::optional<uint32_t>> stored(day.size());
  for (memory::Store store : {memory::Store::kLongTerm, memory::Store::kShortTerm}) {
    std::vector<memory::FeatureId> row_ids;
    const vision::SphericalView part = adaptive.StoreView(store, &row_ids);
    if (part.empty()) continue;
    for (const vision::Match& m :
         vision::MatchDescriptors(day.descriptors(), part.descriptors(), o.matching)) {
      if (!stored[m.query]) stored[m.query] = row_of(row_ids[m.train]);
    }
  }
  // One day row per stored row (the matcher guarantees it per store only
  // when mutual; keep the first otherwise).
  std::vector<vision::Match> matches;
  std::vector<bool> taken(ids.size(), false);
  for (size_t q = 0; q < day.size(); ++q) {
    if (!stored[q] || taken[*stored[q]]) continue;
    taken[*stored[q]] = true;
    matches.push_back({static_cast<uint32_t>(q), *stored[q], 0.0f});
  }
  vision::RelativePoseOptions pose = o.pose;
  pose.inlier_threshold_rad = o.update.match_inlier_threshold_rad;
  const ViewComparison c =
      VerifyMatches(adaptive.features(), day, std::move(matches), pose, o.pose.seed);
  if (!c.pose.ok()) return out;
  for (uint32_t k : c.pose.inlier_indices) {
    const vision::Match& m = c.matches[k];
    out[m.query] = ids[m.train];
  }
  return out;
}

// One day's update on `map` (step 2-7).
DayUpdate UpdateDay(HybridMap& map, int64_t day, std::span<const Keyframe> keyframes,
                    const std::vector<size_t>& rows, const PipelineOptions& o) {
  DayUpdate d;
  d.day = day;
  d.views = static_cast<uint32_t>(rows.size());
  const Localiser localiser(map, ViewMode::kAdaptive, o.localise, o.matching, o.pose);

  // Every view of the day that names a node with a yaw and >= min_matches.
  struct Candidate {
    size_t keyframe = 0;
    uint32_t similarity = 0;
    double yaw = 0.0;
  };
  std::map<NodeId, std::vector<Candidate>> candidates;
  for (size_t row : rows) {
    const LocaliseResult r = localiser.Localise(keyframes[row].view);
    if (!r.best) continue;
    ++d.localised;
    if (!r.yaw_rad || r.similarity < static_cast<uint32_t>(o.update.min_matches)) continue;
    candidates[*r.best].push_back({row, r.similarity, *r.yaw_rad});
  }

  for (auto& [id, list] : candidates) {
    // Best first; ties keep the earlier view (stable over stream order).
    std::stable_sort(list.begin(), list.end(),
                     [](const Candidate& a, const Candidate& b) { return a.similarity > b.similarity; });
    const Candidate& b = list.front();
    MapNode& node = map.nodes.at(id);
    const vision::SphericalView& view = keyframes[b.keyframe].view;
    NodeUpdate u;
    u.node = id;
    u.keyframe = b.keyframe;
    u.candidates = static_cast<uint32_t>(list.size());
    DayRecord& rec = u.record;
    rec.day = day;
    rec.view_time = keyframes[b.keyframe].stamp;
    rec.adaptive_matches = b.similarity;
    rec.static_matches =
        CompareViews(node.static_view, view, o.matching, o.pose, o.localise.seed).similarity;
    rec.yaw_rad = b.yaw;
    const vision::SphericalView transferred = RotateViewIntoNodeFrame(view, b.yaw);
    const std::vector<std::optional<memory::FeatureId>> matched =
        MatchStored(node.adaptive, transferred, o);
    // The next best views (views_per_node): their stored matches are
    // detections too.
    std::vector<memory::FeatureId> detected;
    for (const std::optional<memory::FeatureId>& m : matched) {
      if (m) detected.push_back(*m);
    }
    const size_t views = std::min(list.size(), static_cast<size_t>(o.update.views_per_node));
    for (size_t k = 1; k < views; ++k) {
      const vision::SphericalView other = RotateViewIntoNodeFrame(keyframes[list[k].keyframe].view, list[k].yaw);
      for (const std::optional<memory::FeatureId>& m : MatchStored(node.adaptive, other, o)) {
        if (m) detected.push_back(*m);
      }
    }
    std::sort(detected.begin(), detected.end());
    detected.erase(std::unique(detected.begin(), detected.end()), detected.end());
    u.views_used = static_cast<uint32_t>(views);
    u.matched_stored = static_cast<uint32_t>(detected.size());
    const memory::UpdateReport report = node.adaptive.ApplyDay(transferred, matched, detected);
    rec.added = static_cast<uint32_t>(report.added);
    rec.promoted = static_cast<uint32_t>(report.promoted);
    rec.forgotten = static_cast<uint32_t>(report.forgotten());
    rec.ltm_size = static_cast<uint32_t>(node.adaptive.memory().Count(memory::Store::kLongTerm));
    rec.stm_size = static_cast<uint32_t>(node.adaptive.memory().Count(memory::Store::kShortTerm));
    auto at = std::lower_bound(node.days.begin(), node.days.end(), day,
                               [](const DayRecord& r, int64_t dd) { return r.day < dd; });
    node.days.insert(at, rec);
    d.nodes.push_back(std::move(u));
  }
  map.applied_days.insert(std::lower_bound(map.applied_days.begin(), map.applied_days.end(), day),
                          day);
  FoldDayRecords(map, static_cast<size_t>(o.update.history_days));
  return d;
}

}  // namespace

void FoldDayRecords(HybridMap& map, size_t keep) {
  for (auto& [id, node] : map.nodes) {
    size_t fold = node.days.size() > keep ? node.days.size() - keep : 0;
    while (node.folded.days > 0 && fold < node.days.size() && node.days[fold].day <= node.folded.last_day) ++fold;
    if (fold == 0) continue;
    const auto end = node.days.begin() + static_cast<std::ptrdiff_t>(fold);
    for (auto it = node.days.begin(); it != end; ++it) node.folded.Fold(*it);
    node.days.erase(node.days.begin(), end);
  }
}

int64_t DayNumber(Ticks t, double day_boundary_h) {
  const Ticks boundary =
      static_cast<Ticks>(std::llround(day_boundary_h * static_cast<double>(kTicksPerHour)));
  const Ticks shifted = t - boundary;
  // Floor division (stamps before the epoch give negative days).
  Ticks q = shifted / kTicksPerDay;
  if (shifted % kTicksPerDay != 0 && shifted < 0) --q;
  return q;
}

UpdateResult ApplyDailyUpdate(HybridMap& map, std::span<const Keyframe> keyframes,
                              const PipelineOptions& options) {
  config::ThrowIfInvalid(options.update, "update options");
  config::ThrowIfInvalid(options.localise, "localise options");
  std::map<int64_t, std::vector<size_t>> by_day;
  for (size_t i = 0; i < keyframes.size(); ++i) {
    by_day[DayNumber(keyframes[i].stamp, options.update.day_boundary_h)].push_back(i);
  }
  HybridMap work = map;  // changed in place only on success
  UpdateResult result;
  for (const auto& [day, rows] : by_day) {
    if (std::binary_search(work.applied_days.begin(), work.applied_days.end(), day)) {
      DayUpdate d;
      d.day = day;
      d.skipped = true;
      d.views = static_cast<uint32_t>(rows.size());
      result.days.push_back(std::move(d));
      continue;
    }
    result.days.push_back(UpdateDay(work, day, keyframes, rows, options));
  }
  map = std::move(work);
  return result;
}

}  // namespace evermap::map
