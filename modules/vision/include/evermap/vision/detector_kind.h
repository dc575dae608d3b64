// The feature detector/descriptor families evermap can extract.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace evermap::vision {

enum class DetectorKind : uint8_t {
  kOrbUpright = 1,    // ORB (FAST + Harris) keypoints, rBRIEF computed at angle 0 (default)
  kAkazeUpright = 2,  // AKAZE keypoints, upright MLDB descriptor
  kSift = 3,          // SIFT keypoints and descriptors (float, rotation-invariant)
  kOrb = 4,           // ORB with intensity-centroid orientation (rotation-invariant)
};

// "orb_upright", "akaze_upright", "sift", "orb" (the INI spelling).
std::string_view DetectorKindName(DetectorKind kind);
std::optional<DetectorKind> ParseDetectorKind(std::string_view name);

}  // namespace evermap::vision
