// The input checks of the Renderer (renderer.h: poses within the world's
// bounding box plus Renderer::kPoseMarginM, finite directions, positive
// ranges). Kept out of src/render/, whose -O3 flags make GCC 12 report a
// false -Wrestrict on the message concatenations.
#pragma once

#include <vector>

#include "evermap/sim/renderer.h"

namespace evermap::sim::internal {

// The bounding box of the scene's boxes (the origin for an empty scene)
// grown by Renderer::kPoseMarginM on every side.
Eigen::AlignedBox3d PoseRegionOf(const Scene& scene);
// DataError "<what> <value>: expected a range > 0 m" unless max_range_m > 0.
void CheckMaxRange(double max_range_m, const char* what);
// DataError "ray <i>: direction is not finite" or the CheckPosition error of
// "ray <i> origin" for the first bad ray.
void CheckRays(const Renderer& renderer, const std::vector<Ray>& rays);

}  // namespace evermap::sim::internal
