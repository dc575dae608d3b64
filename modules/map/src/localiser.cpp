#include "evermap/map/localiser.h"

#include <algorithm>
#include <utility>

#include "evermap/core/options.h"
#include "evermap/map/view_similarity.h"
#include "evermap/vision/view_shortlist.h"

namespace evermap::map {

Localiser::Localiser(const HybridMap& map, ViewMode mode, const LocaliseOptions& options,
                     const vision::MatchOptions& matching, const vision::RelativePoseOptions& pose)
    : mode_(mode), options_(options), matching_(matching), pose_(pose) {
  config::ThrowIfInvalid(options_, "localise options");
  config::ThrowIfInvalid(matching_, "matching options");
  config::ThrowIfInvalid(pose_, "relative pose options");
  ids_.reserve(map.nodes.size());
  views_.reserve(map.nodes.size());
  for (const auto& [id, node] : map.nodes) {
    ids_.push_back(id);
    views_.push_back(mode == ViewMode::kStatic ? node.static_view : node.adaptive.LongTermView());
  }
}

LocaliseResult Localiser::Localise(const vision::SphericalView& query) const {
  LocaliseResult r;
  if (views_.empty()) return r;
  std::vector<const vision::DescriptorMatrix*> descriptors;
  descriptors.reserve(views_.size());
  for (const auto& v : views_) descriptors.push_back(&v.descriptors());

  std::vector<vision::ViewMatches> matched;
  std::vector<size_t> verify;
  if (options_.use_shortlist && views_.size() > static_cast<size_t>(options_.shortlist_size)) {
    vision::ShortlistOptions so;
    so.probe_features = options_.probe_features;
    so.shortlist_size = options_.shortlist_size;
    vision::ShortlistResult s =
        vision::MatchAgainstViewsShortlisted(query.descriptors(), descriptors, matching_, so);
    matched = std::move(s.views);
    verify = std::move(s.shortlist);
  } else {
    matched = vision::MatchAgainstViews(query.descriptors(), descriptors, matching_);
    for (size_t i = 0; i < views_.size(); ++i) verify.push_back(i);
  }

  for (size_t i : verify) {
    const ViewComparison c =
        VerifyMatches(views_[i], query, std::move(matched[i].matches), pose_, options_.seed);
    NodeCandidate cand;
    cand.node = ids_[i];
    cand.similarity = c.similarity;
    if (c.pose.ok()) cand.yaw_rad = c.pose.yaw_rad;
    r.candidates.push_back(cand);
  }
  std::sort(r.candidates.begin(), r.candidates.end(),
            [](const NodeCandidate& a, const NodeCandidate& b) {
              return a.similarity != b.similarity ? a.similarity > b.similarity : a.node < b.node;
            });
  if (r.candidates.empty()) return r;
  const NodeCandidate& best = r.candidates.front();
  r.similarity = best.similarity;
  if (best.similarity >= static_cast<uint32_t>(options_.min_similarity) && best.similarity > 0) {
    r.best = best.node;
    r.yaw_rad = best.yaw_rad;
  }
  if (r.candidates.size() > 1) {
    r.runner_up = r.candidates[1].node;
    r.runner_up_similarity = r.candidates[1].similarity;
  }
  return r;
}

}  // namespace evermap::map
