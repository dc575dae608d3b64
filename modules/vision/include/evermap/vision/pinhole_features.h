// Feature extraction from a pinhole (perspective) image: the RGB image of the
// RGB-D camera, the paper's camera for spectral feature places (Krajník et
// al. §IV-B). The paper uses CenSurE keypoints with BRIEF descriptors; neither
// is in Debian's OpenCV (they live in opencv_contrib's xfeatures2d), so this
// uses OpenCV's ORB: FAST keypoints ranked by the Harris score over an image
// pyramid, described by rBRIEF (32-byte binary, Hamming distance) at a fixed
// orientation of 0 - "upright", like the panoramic orb_upright: the camera
// does not roll, and orientation invariance only costs distinctiveness.
//
// Output: a FeatureSet with pixel positions, bearings from the intrinsics
// (pinhole_camera.h) and descriptors, strongest keypoints first as ORB
// returns them. Deterministic: the same image gives the same set.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "evermap/vision/feature_set.h"
#include "evermap/vision/image_view.h"
#include "evermap/vision/pinhole_camera.h"

namespace evermap::config {
class IniSection;
}

namespace evermap::vision {

struct PinholeFeatureOptions {
  int max_features = 500;     // ORB's budget (strongest kept)
  int fast_threshold = 20;
  int pyramid_levels = 8;
  double pyramid_scale = 1.2;

  // Keys: max_features, fast_threshold, pyramid_levels, pyramid_scale; all
  // optional.
  static PinholeFeatureOptions FromConfig(const config::IniSection& section);
  std::optional<std::string> Validate() const;
};

// Not thread-safe (it owns one OpenCV detector): one extractor per thread.
class PinholeFeatureExtractor {
 public:
  // ConfigError for invalid options or intrinsics.
  PinholeFeatureExtractor(const PinholeFeatureOptions& options, const PinholeIntrinsics& camera);
  ~PinholeFeatureExtractor();
  PinholeFeatureExtractor(PinholeFeatureExtractor&&) noexcept;
  PinholeFeatureExtractor& operator=(PinholeFeatureExtractor&&) noexcept;

  const PinholeIntrinsics& camera() const;
  // The image must have the camera's size and 1 or 3 (BGR) channels
  // (DataError otherwise); a textureless image gives an empty set.
  FeatureSet Extract(const ImageView& image);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace evermap::vision
