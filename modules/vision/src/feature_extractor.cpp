// FeatureExtractor: OpenCV detectors behind the steps described in features.h.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "evermap/core/error.h"
#include "evermap/core/options.h"
#include "evermap/vision/features.h"
#include "keypoint_selection.h"

namespace evermap::vision {

namespace {

constexpr int kOrbPatchSize = 31;  // ORB's patch and edge threshold (OpenCV defaults)
constexpr int kAkazeSiftPadding = 96;

int CandidateCount(const FeatureOptions& o) {
  return static_cast<int>(std::ceil(o.max_features * o.candidate_factor));
}

cv::Ptr<cv::Feature2D> MakeDetector(const FeatureOptions& o) {
  switch (o.detector) {
    case DetectorKind::kOrbUpright:
    case DetectorKind::kOrb:
      return cv::ORB::create(CandidateCount(o), static_cast<float>(o.pyramid_scale),
                             o.pyramid_levels, kOrbPatchSize, 0, 2, cv::ORB::HARRIS_SCORE,
                             kOrbPatchSize, o.fast_threshold);
    case DetectorKind::kAkazeUpright:
      return cv::AKAZE::create(cv::AKAZE::DESCRIPTOR_MLDB_UPRIGHT, 0, 3,
                               static_cast<float>(o.akaze_threshold));
    case DetectorKind::kSift:
      return cv::SIFT::create(CandidateCount(o), 3, o.sift_contrast_threshold);
  }
  return {};
}

// Enough wrapped columns that the largest patch of a keypoint centred inside
// the image never reaches the end of the padding.
int SeamPadding(const FeatureOptions& o) {
  if (o.detector == DetectorKind::kOrbUpright || o.detector == DetectorKind::kOrb) {
    const double top_scale = std::pow(o.pyramid_scale, o.pyramid_levels - 1);
    return static_cast<int>(std::ceil(kOrbPatchSize * top_scale)) + 2;
  }
  return kAkazeSiftPadding;
}

cv::Mat ToGray(const ImageView& image) {
  // const_cast: cv::Mat has no read-only header; the data is never written.
  const int type = image.channels == 3 ? CV_8UC3 : CV_8UC1;
  cv::Mat wrapped(image.height, image.width, type, const_cast<uint8_t*>(image.data),
                  image.stride_bytes);
  if (image.channels == 1) return wrapped;
  cv::Mat gray;
  cv::cvtColor(wrapped, gray, cv::COLOR_BGR2GRAY);
  return gray;
}

}  // namespace

struct FeatureExtractor::Impl {
  FeatureOptions options;
  cv::Ptr<cv::Feature2D> detector;
  int padding = 0;
};

FeatureExtractor::FeatureExtractor(const FeatureOptions& options) : impl_(std::make_unique<Impl>()) {
  config::ThrowIfInvalid(options, "feature options");
  impl_->options = options;
  impl_->detector = MakeDetector(options);
  impl_->padding = SeamPadding(options);
}

FeatureExtractor::~FeatureExtractor() = default;
FeatureExtractor::FeatureExtractor(FeatureExtractor&&) noexcept = default;
FeatureExtractor& FeatureExtractor::operator=(FeatureExtractor&&) noexcept = default;

const FeatureOptions& FeatureExtractor::options() const { return impl_->options; }
int FeatureExtractor::SeamPaddingColumns() const { return impl_->padding; }

SphericalView FeatureExtractor::Extract(const ImageView& image, const EquirectCamera& camera) {
  const FeatureOptions& o = impl_->options;
  if (image.data == nullptr || image.width != camera.width() || image.height != camera.height() ||
      (image.channels != 1 && image.channels != 3) ||
      image.stride_bytes < static_cast<size_t>(image.width * image.channels)) {
    throw DataError("feature extraction: image " + std::to_string(image.width) + " x " +
                    std::to_string(image.height) + " with " + std::to_string(image.channels) +
                    " channels: expected " + std::to_string(camera.width()) + " x " +
                    std::to_string(camera.height()) + " (the camera model) with 1 or 3 channels");
  }
  const cv::Mat gray = ToGray(image);
  const int pad = std::min(impl_->padding, camera.width());
  cv::Mat padded;
  cv::copyMakeBorder(gray, padded, 0, 0, pad, pad, cv::BORDER_WRAP);

  std::vector<cv::KeyPoint> detected;
  impl_->detector->detect(padded, detected);

  std::vector<internal::Candidate> candidates;
  candidates.reserve(detected.size());
  const double w = camera.width();
  const double h = camera.height();
  for (size_t i = 0; i < detected.size(); ++i) {
    const cv::KeyPoint& k = detected[i];
    const double u = k.pt.x - pad;
    const double v = k.pt.y;
    if (u < -0.5 || u >= w - 0.5 || v < -0.5 || v > h - 0.5) continue;  // a padding copy
    candidates.push_back({{u, v}, k.response, k.size, k.octave, static_cast<int>(i)});
  }
  internal::RemoveSeamDuplicates(camera, 2.0, candidates);
  internal::ApplyElevationMask(camera, o, candidates);
  internal::SelectBucketed(camera, o, candidates);

  std::vector<cv::KeyPoint> selected;
  selected.reserve(candidates.size());
  for (const internal::Candidate& c : candidates) {
    cv::KeyPoint k = detected[static_cast<size_t>(c.source_index)];
    if (o.detector == DetectorKind::kOrbUpright) k.angle = 0.0f;
    selected.push_back(k);
  }
  // compute() may drop keypoints it cannot describe; `selected` is updated.
  cv::Mat descriptors;
  if (!selected.empty()) impl_->detector->compute(padded, selected, descriptors);

  const bool binary = o.detector != DetectorKind::kSift;
  DescriptorMatrix matrix(binary ? DescriptorKind::kBinary : DescriptorKind::kFloat,
                          selected.empty() ? (binary ? 32 : 128) : descriptors.cols);
  matrix.Reserve(selected.size());
  std::vector<ViewKeypoint> keypoints;
  keypoints.reserve(selected.size());
  for (size_t i = 0; i < selected.size(); ++i) {
    const cv::KeyPoint& k = selected[i];
    double u = k.pt.x - pad;
    if (u >= w - 0.5) u -= w;  // defensive: stay inside [-0.5, W - 0.5)
    if (u < -0.5) u += w;
    keypoints.push_back({{u, std::clamp<double>(k.pt.y, -0.5, h - 0.5)}, k.response, k.size,
                         k.octave});
    if (binary) {
      matrix.AppendBinary({descriptors.ptr<uint8_t>(static_cast<int>(i)),
                           static_cast<size_t>(descriptors.cols)});
    } else {
      matrix.AppendFloat({descriptors.ptr<float>(static_cast<int>(i)),
                          static_cast<size_t>(descriptors.cols)});
    }
  }
  return SphericalView(camera, o.detector, std::move(keypoints), std::move(matrix));
}

}  // namespace evermap::vision
