// Keypoint filtering shared by every detector (see features.h, steps 3-5):
// seam de-duplication, elevation mask and the bucketed feature budget.
// Works on level-0 image coordinates of the unpadded panorama.
#pragma once

#include <vector>

#include "evermap/vision/equirect_camera.h"
#include "evermap/vision/features.h"

namespace evermap::vision::internal {

struct Candidate {
  Pixel pixel;
  float response = 0.0f;
  float size_px = 0.0f;
  int octave = 0;
  int source_index = 0;  // index into the detector's keypoint list
};

// Candidates in the same pyramid octave closer than `radius_px` across the
// seam (wrapped column distance) are merged, keeping the stronger.
void RemoveSeamDuplicates(const EquirectCamera& camera, double radius_px,
                          std::vector<Candidate>& candidates);

// Keeps candidates whose elevation is within the options' mask.
void ApplyElevationMask(const EquirectCamera& camera, const FeatureOptions& options,
                        std::vector<Candidate>& candidates);

// Reduces `candidates` to at most options.max_features by bucketing, in a
// deterministic order (by response, then position).
void SelectBucketed(const EquirectCamera& camera, const FeatureOptions& options,
                    std::vector<Candidate>& candidates);

}  // namespace evermap::vision::internal
