// AdaptiveView: a node's spherical view that adapts (Dayoub et al.): every
// stored feature (keypoint + descriptor, in the node's frame) with an
// identity, and the STM/LTM memory over those identities. The LTM features
// are the node's current reference view; STM features are candidates.
//
// Invariant: ids() is strictly ascending, ids()[i] is the identity of row i
// of features(), and the set of ids equals the set the memory holds.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "evermap/memory/feature_memory.h"
#include "evermap/vision/spherical_view.h"

namespace evermap::map {

class AdaptiveView {
 public:
  // No features, default memory options, a 1 x 1 camera.
  AdaptiveView() = default;

  // The teach view: all its features enter LTM at S1, identities 0..n-1.
  static AdaptiveView FromTeachView(const vision::SphericalView& view,
                                    const memory::MemoryOptions& options);
  // Rebuilds a view from stored parts; DataError if the parts disagree (row
  // counts, ids not ascending or not those of the memory, next_id not above
  // every id).
  static AdaptiveView FromParts(memory::FeatureMemory memory, std::vector<memory::FeatureId> ids,
                                vision::SphericalView features, memory::FeatureId next_id);

  const memory::FeatureMemory& memory() const { return memory_; }
  const std::vector<memory::FeatureId>& ids() const { return ids_; }
  // Every stored feature (LTM and STM), row i has identity ids()[i].
  const vision::SphericalView& features() const { return features_; }
  // The identity the next new feature receives.
  memory::FeatureId next_id() const { return next_id_; }

  // The features of one store as a view (row order: ascending identity),
  // with the identity of each row in `row_ids` if given.
  vision::SphericalView StoreView(memory::Store store,
                                  std::vector<memory::FeatureId>* row_ids = nullptr) const;
  // The reference view: the LTM features.
  vision::SphericalView LongTermView(std::vector<memory::FeatureId>* row_ids = nullptr) const {
    return StoreView(memory::Store::kLongTerm, row_ids);
  }

  // One sleep phase. `day_view` is the day's chosen view already expressed in
  // the node's frame (same camera and detector as the stored features);
  // matched[i] is the stored identity day_view row i matched, or nullopt for
  // a feature the node has not stored (it gets a fresh identity and enters
  // STM). Matched features keep their stored keypoint and descriptor;
  // forgotten features are dropped. DataError if sizes differ, a matched
  // identity is not stored or repeats, or the view's camera/detector differ.
  memory::UpdateReport ApplyDay(const vision::SphericalView& day_view,
                                std::span<const std::optional<memory::FeatureId>> matched);
  // The same sleep phase, where `also_detected` are stored identities seen
  // in the day's other views of the node (daily_update.h, views_per_node):
  // they count as detections too; identities already in `matched` or
  // repeated are counted once. DataError if one is not stored.
  memory::UpdateReport ApplyDay(const vision::SphericalView& day_view,
                                std::span<const std::optional<memory::FeatureId>> matched,
                                std::span<const memory::FeatureId> also_detected);

  friend bool operator==(const AdaptiveView&, const AdaptiveView&) = default;

 private:
  memory::FeatureMemory memory_;
  std::vector<memory::FeatureId> ids_;
  vision::SphericalView features_;
  memory::FeatureId next_id_ = 0;
};

}  // namespace evermap::map
