#include "evermap/vision/detector_kind.h"

namespace evermap::vision {

std::string_view DetectorKindName(DetectorKind kind) {
  switch (kind) {
    case DetectorKind::kOrbUpright:
      return "orb_upright";
    case DetectorKind::kAkazeUpright:
      return "akaze_upright";
    case DetectorKind::kSift:
      return "sift";
    case DetectorKind::kOrb:
      return "orb";
  }
  return "unknown";
}

std::optional<DetectorKind> ParseDetectorKind(std::string_view name) {
  for (DetectorKind k : {DetectorKind::kOrbUpright, DetectorKind::kAkazeUpright, DetectorKind::kSift,
                         DetectorKind::kOrb}) {
    if (DetectorKindName(k) == name) return k;
  }
  return std::nullopt;
}

}  // namespace evermap::vision
