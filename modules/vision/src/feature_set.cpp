#include "evermap/vision/feature_set.h"

#include <cmath>

#include "evermap/vision/spherical_view.h"

namespace evermap::vision {

std::optional<std::string> FeatureSet::Check() const {
  if (pixels.size() != bearings.size() || descriptors.rows() != bearings.size()) {
    return "feature set: " + std::to_string(bearings.size()) + " bearings, " +
           std::to_string(pixels.size()) + " pixels and " + std::to_string(descriptors.rows()) +
           " descriptor rows (must be equal)";
  }
  for (size_t i = 0; i < bearings.size(); ++i) {
    if (!bearings[i].allFinite() || std::abs(bearings[i].norm() - 1.0) > 1e-6) {
      return "feature set: bearing " + std::to_string(i) + " is not a finite unit vector";
    }
  }
  return std::nullopt;
}

FeatureSet FeatureSetOf(const SphericalView& view) {
  FeatureSet set;
  set.bearings = view.bearings();
  set.pixels.reserve(view.size());
  for (const ViewKeypoint& k : view.keypoints()) set.pixels.push_back(k.pixel);
  set.descriptors = view.descriptors();
  return set;
}

}  // namespace evermap::vision
