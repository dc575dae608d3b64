#include "evermap/map/daily_update_stream.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "evermap/core/options.h"

namespace evermap::map {

DailyUpdateStream::DailyUpdateStream(HybridMap& map, const PipelineOptions& options)
    : map_(map),
      options_(options),
      localiser_(map, ViewMode::kAdaptive, options.localise, options.matching, options.pose) {
  config::ThrowIfInvalid(options_.update, "update options");
}

size_t DailyUpdateStream::kept() const {
  size_t n = first_ ? 1 : 0;
  for (const auto& [id, list] : best_) n += list.size();
  return n;
}

void DailyUpdateStream::Open(int64_t day) {
  open_day_ = day;
  skipping_ = std::binary_search(map_.applied_days.begin(), map_.applied_days.end(), day);
  views_ = 0;
  localised_ = 0;
  candidates_.clear();
  best_.clear();
  first_.reset();
}

DailyUpdateStream::Added DailyUpdateStream::Add(Keyframe keyframe) {
  Added out;
  out.day = DayNumber(keyframe.stamp, options_.update.day_boundary_h);
  if (open_day_ && out.day > *open_day_) out.closed = Close();
  out.localised = localiser_.Localise(keyframe.view);
  if (open_day_ && out.day < *open_day_) {
    out.late = true;
    ++late_;
    return out;
  }
  if (!open_day_) Open(out.day);
  const uint32_t arrival = views_++;
  if (skipping_) return out;
  const LocaliseResult& r = out.localised;
  if (r.best) ++localised_;
  if (r.best && r.yaw_rad && r.similarity >= static_cast<uint32_t>(options_.update.min_matches)) {
    ++candidates_[*r.best];
    std::vector<Held>& list = best_[*r.best];
    // ApplyDailyUpdate's rank: most similar first, ties the earlier stamp,
    // then the earlier arrival (its rows are in stamp order, stable).
    const auto before = [&](const Held& h) {
      if (h.similarity != r.similarity) return h.similarity < r.similarity;
      if (h.keyframe.stamp != keyframe.stamp) return h.keyframe.stamp > keyframe.stamp;
      return false;  // equal stamps: the one held arrived earlier
    };
    const auto at = std::find_if(list.begin(), list.end(), before);
    const size_t keep = static_cast<size_t>(options_.update.views_per_node);
    if (static_cast<size_t>(at - list.begin()) < keep) {
      list.insert(at, Held{r.similarity, arrival, std::move(keyframe)});
      if (list.size() > keep) list.pop_back();
      first_.reset();  // something is kept: the day is applied through it
      return out;
    }
  }
  if (arrival == 0 && best_.empty()) first_ = Held{r.similarity, arrival, std::move(keyframe)};
  return out;
}

std::optional<DayUpdate> DailyUpdateStream::Close() {
  if (!open_day_) return std::nullopt;
  const int64_t day = *open_day_;
  DayUpdate d;
  if (skipping_) {
    d.day = day;
    d.skipped = true;
    d.views = views_;
    open_day_.reset();
    return d;
  }
  std::vector<Held> held;
  for (auto& [id, list] : best_) {
    for (Held& h : list) held.push_back(std::move(h));
  }
  if (first_) held.push_back(std::move(*first_));
  std::sort(held.begin(), held.end(), [](const Held& a, const Held& b) {
    return a.keyframe.stamp != b.keyframe.stamp ? a.keyframe.stamp < b.keyframe.stamp : a.arrival < b.arrival;
  });
  std::vector<Keyframe> keyframes;
  keyframes.reserve(held.size());
  for (Held& h : held) keyframes.push_back(std::move(h.keyframe));

  UpdateResult result = ApplyDailyUpdate(map_, keyframes, options_);
  if (result.days.size() != 1 || result.days.front().day != day || result.days.front().skipped) {
    throw std::logic_error("DailyUpdateStream: day " + std::to_string(day) + " did not apply as one day");
  }
  d = std::move(result.days.front());
  d.views = views_;
  d.localised = localised_;
  for (NodeUpdate& u : d.nodes) {
    u.candidates = candidates_.at(u.node);
    u.keyframe = held.at(u.keyframe).arrival;
  }
  open_day_.reset();
  localiser_ = Localiser(map_, ViewMode::kAdaptive, options_.localise, options_.matching, options_.pose);
  return d;
}

}  // namespace evermap::map
