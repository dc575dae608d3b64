// A set of image features as the spectral feature places take them (V(t) of
// Krajník et al. §IV-B): per feature its image position, its unit bearing in
// the camera frame (x forward, y left, z up) and its descriptor row. Built
// from a pinhole image (pinhole_features.h) or from a panorama's
// SphericalView (FeatureSetOf), so the places do not care which camera.
//
// Invariant (Check): pixels, bearings and descriptor rows have one entry per
// feature; bearings are finite unit vectors.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "evermap/vision/descriptors.h"
#include "evermap/vision/equirect_camera.h"

namespace evermap::vision {

class SphericalView;

struct FeatureSet {
  std::vector<Pixel> pixels;
  std::vector<Eigen::Vector3d> bearings;
  DescriptorMatrix descriptors;

  size_t size() const { return bearings.size(); }
  bool empty() const { return bearings.empty(); }
  // Message naming the first broken invariant, or nullopt.
  std::optional<std::string> Check() const;
};

// The features of a panorama (pixels are equirectangular).
FeatureSet FeatureSetOf(const SphericalView& view);

}  // namespace evermap::vision
