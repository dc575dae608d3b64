// Panoramic feature extraction: turns an equirectangular image into a
// SphericalView.
//
// Steps (FeatureExtractor::Extract):
//  1. Seam handling: the grey image is padded left and right with columns
//     wrapped around from the other side (cv::BORDER_WRAP), wide enough for
//     the detector's largest patch, so a feature on the +-180 deg seam sees
//     the same neighbourhood as anywhere else.
//  2. Detection on the padded image with the configured detector, asking
//     for candidate_factor * max_features candidates (ORB, SIFT; AKAZE has no
//     count limit and keeps everything above its threshold).
//  3. Keypoints centred in the padding are dropped (they are copies of
//     keypoints inside the image); near-duplicates that the pyramid's
//     resampling produces on both sides of the seam are merged (the stronger
//     one kept).
//  4. Elevation mask: keypoints outside [elevation_min, elevation_max] go.
//  5. Budget with spatial bucketing: the image is cut into bucket_cols x
//     bucket_rows cells; each cell keeps its strongest ceil(max_features /
//     cells) keypoints, and any budget left over goes to the strongest of
//     the rest, so texture-rich areas cannot starve the others.
//  6. Descriptors are computed for the kept keypoints only, on the padded
//     image. "Upright" kinds describe every patch at a fixed orientation of
//     0: a robot's panorama camera does not roll, so orientation invariance
//     only costs distinctiveness (and upright descriptors change when the
//     patch rotates - tested).
//
// Detectors: orb_upright (default; OpenCV ORB keypoints, rBRIEF at angle 0,
// 32-byte binary), orb (ORB with orientation), akaze_upright (AKAZE with
// the upright MLDB descriptor, 61-byte binary), sift (128 floats).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "evermap/vision/detector_kind.h"
#include "evermap/vision/equirect_camera.h"
#include "evermap/vision/image_view.h"
#include "evermap/vision/spherical_view.h"

namespace evermap::config {
class IniSection;
}

namespace evermap::vision {

struct FeatureOptions {
  DetectorKind detector = DetectorKind::kOrbUpright;  // key "detector"
  int max_features = 1000;                            // the budget
  int bucket_cols = 16;                               // bucketing grid over azimuth
  int bucket_rows = 4;                                //   ... and elevation
  // Detector candidates per budgeted feature (>= 1). ORB keeps only its
  // strongest candidates, so a small factor lets a few high-contrast objects
  // (a chessboard) take the whole budget before bucketing can spread it.
  double candidate_factor = 5.0;
  // Elevation mask (keys elevation_min_deg / elevation_max_deg): features
  // outside it are dropped (e.g. the robot's own body below the horizon).
  double elevation_min_rad = -1.5707963267948966;
  double elevation_max_rad = 1.5707963267948966;
  // ORB/FAST settings (orb, orb_upright).
  int fast_threshold = 20;
  int pyramid_levels = 8;
  double pyramid_scale = 1.2;
  // AKAZE detector response threshold (akaze_upright).
  double akaze_threshold = 0.001;
  // SIFT contrast threshold (sift).
  double sift_contrast_threshold = 0.04;

  // Keys: detector, max_features, bucket_cols, bucket_rows, candidate_factor,
  // elevation_min_deg, elevation_max_deg, fast_threshold, pyramid_levels,
  // pyramid_scale, akaze_threshold, sift_contrast_threshold; all optional.
  static FeatureOptions FromConfig(const config::IniSection& section);
  // Message naming the first violated rule, or nullopt.
  std::optional<std::string> Validate() const;
};

// Extracts SphericalViews from images. Construction validates the options
// (ConfigError on invalid ones) and creates the OpenCV detector once.
// Not thread-safe: use one extractor per thread.
class FeatureExtractor {
 public:
  explicit FeatureExtractor(const FeatureOptions& options);
  ~FeatureExtractor();
  FeatureExtractor(FeatureExtractor&&) noexcept;
  FeatureExtractor& operator=(FeatureExtractor&&) noexcept;

  const FeatureOptions& options() const;
  // Columns of wrap-around padding added on each side (before clamping to W).
  int SeamPaddingColumns() const;

  // The image must be camera.width() x camera.height() with 1 or 3
  // channels (DataError otherwise). A blank or textureless image gives an
  // empty view, not an error. Deterministic: the same image gives the same
  // view.
  SphericalView Extract(const ImageView& image, const EquirectCamera& camera);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace evermap::vision
