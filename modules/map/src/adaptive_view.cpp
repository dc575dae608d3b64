#include "evermap/map/adaptive_view.h"

#include <algorithm>
#include <string>

#include "evermap/core/error.h"

namespace evermap::map {

namespace {

using memory::FeatureId;

// Appends row `i` of `from` to `to` (same kind and dims).
void AppendRow(const vision::DescriptorMatrix& from, size_t i, vision::DescriptorMatrix& to) {
  if (from.is_binary()) {
    to.AppendBinary(from.BinaryRow(i));
  } else {
    to.AppendFloat(from.FloatRow(i));
  }
}

// Rows `rows` of `view`, in that order, as a new view of the same camera.
vision::SphericalView SelectRows(const vision::SphericalView& view, std::span<const size_t> rows) {
  std::vector<vision::ViewKeypoint> keypoints;
  keypoints.reserve(rows.size());
  vision::DescriptorMatrix descriptors(view.descriptors().kind(), view.descriptors().dims());
  descriptors.Reserve(rows.size());
  for (size_t r : rows) {
    keypoints.push_back(view.keypoints()[r]);
    AppendRow(view.descriptors(), r, descriptors);
  }
  return vision::SphericalView(view.camera(), view.detector(), std::move(keypoints),
                               std::move(descriptors));
}

}  // namespace

AdaptiveView AdaptiveView::FromTeachView(const vision::SphericalView& view,
                                         const memory::MemoryOptions& options) {
  AdaptiveView a;
  a.memory_ = memory::FeatureMemory(options);
  a.ids_.resize(view.size());
  for (size_t i = 0; i < view.size(); ++i) a.ids_[i] = i;
  a.memory_.SeedLongTerm(a.ids_);
  a.features_ = view;
  a.next_id_ = view.size();
  return a;
}

AdaptiveView AdaptiveView::FromParts(memory::FeatureMemory memory, std::vector<FeatureId> ids,
                                     vision::SphericalView features, FeatureId next_id) {
  if (ids.size() != features.size()) {
    throw DataError("adaptive view: " + std::to_string(ids.size()) + " ids for " +
                    std::to_string(features.size()) + " features");
  }
  if (ids.size() != memory.size()) {
    throw DataError("adaptive view: " + std::to_string(ids.size()) + " features but the memory holds " +
                    std::to_string(memory.size()));
  }
  for (size_t i = 0; i < ids.size(); ++i) {
    if (ids[i] != memory.entries()[i].id) {
      throw DataError("adaptive view: feature " + std::to_string(i) + " has id " +
                      std::to_string(ids[i]) + ", the memory's entry " + std::to_string(i) +
                      " is id " + std::to_string(memory.entries()[i].id));
    }
  }
  if (!ids.empty() && next_id <= ids.back()) {
    throw DataError("adaptive view: next id " + std::to_string(next_id) +
                    " is not above the largest id " + std::to_string(ids.back()));
  }
  AdaptiveView a;
  a.memory_ = std::move(memory);
  a.ids_ = std::move(ids);
  a.features_ = std::move(features);
  a.next_id_ = next_id;
  return a;
}

vision::SphericalView AdaptiveView::StoreView(memory::Store store,
                                              std::vector<FeatureId>* row_ids) const {
  std::vector<size_t> rows;
  if (row_ids != nullptr) row_ids->clear();
  const auto& entries = memory_.entries();
  for (size_t i = 0; i < entries.size(); ++i) {
    if (entries[i].state.store != store) continue;
    rows.push_back(i);
    if (row_ids != nullptr) row_ids->push_back(entries[i].id);
  }
  return SelectRows(features_, rows);
}

memory::UpdateReport AdaptiveView::ApplyDay(const vision::SphericalView& day_view,
                                            std::span<const std::optional<FeatureId>> matched) {
  return ApplyDay(day_view, matched, {});
}

memory::UpdateReport AdaptiveView::ApplyDay(const vision::SphericalView& day_view,
                                            std::span<const std::optional<FeatureId>> matched,
                                            std::span<const FeatureId> also_detected) {
  if (matched.size() != day_view.size()) {
    throw DataError("adaptive view: " + std::to_string(matched.size()) + " match entries for a view of " +
                    std::to_string(day_view.size()) + " features");
  }
  if (!features_.empty() &&
      (!(day_view.camera() == features_.camera()) || day_view.detector() != features_.detector() ||
       day_view.descriptors().kind() != features_.descriptors().kind() ||
       day_view.descriptors().dims() != features_.descriptors().dims())) {
    throw DataError("adaptive view: the day's view has a different camera or detector than the node");
  }
  // Identities of the day's view: the stored one where matched, else fresh.
  std::vector<FeatureId> view_ids(day_view.size());
  std::vector<std::pair<FeatureId, size_t>> fresh;  // (new id, row of day_view)
  FeatureId next = next_id_;
  for (size_t i = 0; i < matched.size(); ++i) {
    if (matched[i]) {
      if (!std::binary_search(ids_.begin(), ids_.end(), *matched[i])) {
        throw DataError("adaptive view: day view feature " + std::to_string(i) +
                        " matched id " + std::to_string(*matched[i]) + ", which the node does not store");
      }
      view_ids[i] = *matched[i];
    } else {
      view_ids[i] = next;
      fresh.emplace_back(next++, i);
    }
  }
  if (!also_detected.empty()) {
    std::vector<FeatureId> seen(view_ids.begin(), view_ids.end());
    std::sort(seen.begin(), seen.end());
    std::vector<FeatureId> extra(also_detected.begin(), also_detected.end());
    std::sort(extra.begin(), extra.end());
    extra.erase(std::unique(extra.begin(), extra.end()), extra.end());
    for (FeatureId id : extra) {
      if (!std::binary_search(ids_.begin(), ids_.end(), id)) {
        throw DataError("adaptive view: a feature detected in another view of the day has id " +
                        std::to_string(id) + ", which the node does not store");
      }
      if (!std::binary_search(seen.begin(), seen.end(), id)) view_ids.push_back(id);
    }
  }
  memory::UpdateReport report = memory_.Update(view_ids);  // throws on repeats, changes nothing

  // Rebuild the feature rows: survivors (ascending ids) then the fresh ones
  // (ids above every stored id, so the order stays ascending).
  std::vector<vision::ViewKeypoint> keypoints;
  const vision::DescriptorMatrix& old = features_.descriptors();
  const vision::DescriptorMatrix& day = day_view.descriptors();
  vision::DescriptorMatrix descriptors(features_.empty() ? day.kind() : old.kind(),
                                       features_.empty() ? day.dims() : old.dims());
  std::vector<FeatureId> ids;
  keypoints.reserve(memory_.size());
  descriptors.Reserve(memory_.size());
  ids.reserve(memory_.size());
  auto gone = report.forgotten_ids.begin();
  for (size_t i = 0; i < ids_.size(); ++i) {
    if (gone != report.forgotten_ids.end() && *gone == ids_[i]) {
      ++gone;
      continue;
    }
    ids.push_back(ids_[i]);
    keypoints.push_back(features_.keypoints()[i]);
    AppendRow(old, i, descriptors);
  }
  for (const auto& [id, row] : fresh) {
    ids.push_back(id);
    keypoints.push_back(day_view.keypoints()[row]);
    AppendRow(day, row, descriptors);
  }
  const vision::EquirectCamera camera = features_.empty() ? day_view.camera() : features_.camera();
  const vision::DetectorKind detector = features_.empty() ? day_view.detector() : features_.detector();
  features_ = vision::SphericalView(camera, detector, std::move(keypoints), std::move(descriptors));
  ids_ = std::move(ids);
  next_id_ = next;
  return report;
}

}  // namespace evermap::map
