#include "evermap/map/view_similarity.h"

#include <algorithm>
#include <random>
#include <utility>

namespace evermap::map {

uint32_t SimilarityOf(const vision::RelativePose& pose) {
  return static_cast<uint32_t>(std::max(0, pose.inliers));
}

ViewComparison VerifyMatches(const vision::SphericalView& reference,
                             const vision::SphericalView& query, std::vector<vision::Match> matches,
                             const vision::RelativePoseOptions& pose, uint64_t seed) {
  ViewComparison c;
  c.matches = std::move(matches);
  std::mt19937_64 rng(seed);
  c.pose = vision::EstimateRelativePose(reference, query, c.matches, pose, rng);
  c.similarity = SimilarityOf(c.pose);
  return c;
}

ViewComparison CompareViews(const vision::SphericalView& reference,
                            const vision::SphericalView& query,
                            const vision::MatchOptions& matching,
                            const vision::RelativePoseOptions& pose, uint64_t seed) {
  return VerifyMatches(
      reference, query,
      vision::MatchDescriptors(query.descriptors(), reference.descriptors(), matching), pose, seed);
}

}  // namespace evermap::map
