// The similarity of two views (Dayoub et al. §3: the number of matched
// feature points), here geometrically verified: descriptor matches
// (MatchDescriptors, query -> reference) that are inliers of the planar
// relative pose (EstimateRelativePose). Shared by teach, localisation and
// the daily update so that all three measure the same thing.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "evermap/vision/matching.h"
#include "evermap/vision/relative_pose.h"
#include "evermap/vision/spherical_view.h"

namespace evermap::map {

struct ViewComparison {
  std::vector<vision::Match> matches;  // query rows -> reference rows
  vision::RelativePose pose;           // reference = A, query = B
  uint32_t similarity = 0;             // pose.inliers (0 when nothing was estimated)
};

// The similarity of an estimated pose: its inlier count, also when the
// inliers were too few to accept the pose.
uint32_t SimilarityOf(const vision::RelativePose& pose);

// Matches and verifies `query` against `reference`; the generator is seeded
// with `seed` for this call only, so the result does not depend on what was
// compared before.
ViewComparison CompareViews(const vision::SphericalView& reference,
                            const vision::SphericalView& query,
                            const vision::MatchOptions& matching,
                            const vision::RelativePoseOptions& pose, uint64_t seed);
// The same with matches already computed (query -> reference rows).
ViewComparison VerifyMatches(const vision::SphericalView& reference,
                             const vision::SphericalView& query, std::vector<vision::Match> matches,
                             const vision::RelativePoseOptions& pose, uint64_t seed);

}  // namespace evermap::map
