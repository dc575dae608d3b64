#include "evermap/vision/pinhole_features.h"

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/option_table.h"
#include "evermap/core/options.h"

namespace evermap::vision {

namespace {

constexpr int kOrbPatchSize = 31;  // OpenCV's default patch and edge threshold

const config::OptionTable<PinholeFeatureOptions>& Table() {
  using O = PinholeFeatureOptions;
  using config::Range;
  static const config::OptionTable<O> table = {
      config::Integer("max_features", &O::max_features, Range::Closed(1, 100000)),
      config::Integer("fast_threshold", &O::fast_threshold, Range::Closed(1, 255)),
      config::Integer("pyramid_levels", &O::pyramid_levels, Range::Closed(1, 16)),
      config::Number("pyramid_scale", &O::pyramid_scale, Range::OpenClosed(1, 2)),
  };
  return table;
}

}  // namespace

PinholeFeatureOptions PinholeFeatureOptions::FromConfig(const config::IniSection& s) {
  return config::ReadOptions(s, Table());
}

std::optional<std::string> PinholeFeatureOptions::Validate() const {
  return config::ValidateOptions(*this, Table()).Error();
}

struct PinholeFeatureExtractor::Impl {
  PinholeIntrinsics camera;
  cv::Ptr<cv::ORB> orb;
};

PinholeFeatureExtractor::PinholeFeatureExtractor(const PinholeFeatureOptions& options,
                                                 const PinholeIntrinsics& camera)
    : impl_(std::make_unique<Impl>()) {
  config::ThrowIfInvalid(options, "pinhole feature options");
  config::ThrowIfInvalid(camera, "pinhole camera");
  impl_->camera = camera;
  impl_->orb = cv::ORB::create(options.max_features, static_cast<float>(options.pyramid_scale),
                               options.pyramid_levels, kOrbPatchSize, 0, 2, cv::ORB::HARRIS_SCORE,
                               kOrbPatchSize, options.fast_threshold);
}

PinholeFeatureExtractor::~PinholeFeatureExtractor() = default;
PinholeFeatureExtractor::PinholeFeatureExtractor(PinholeFeatureExtractor&&) noexcept = default;
PinholeFeatureExtractor& PinholeFeatureExtractor::operator=(PinholeFeatureExtractor&&) noexcept = default;

const PinholeIntrinsics& PinholeFeatureExtractor::camera() const { return impl_->camera; }

FeatureSet PinholeFeatureExtractor::Extract(const ImageView& image) {
  const PinholeIntrinsics& k = impl_->camera;
  if (image.data == nullptr || image.width != k.width || image.height != k.height ||
      (image.channels != 1 && image.channels != 3) ||
      image.stride_bytes < static_cast<size_t>(image.width * image.channels)) {
    throw DataError("pinhole feature extraction: image " + std::to_string(image.width) + " x " +
                    std::to_string(image.height) + " with " + std::to_string(image.channels) +
                    " channels: expected " + std::to_string(k.width) + " x " +
                    std::to_string(k.height) + " (the camera model) with 1 or 3 channels");
  }
  // const_cast: cv::Mat has no read-only header; the data is never written.
  const cv::Mat wrapped(image.height, image.width, image.channels == 3 ? CV_8UC3 : CV_8UC1,
                        const_cast<uint8_t*>(image.data), image.stride_bytes);
  cv::Mat gray = wrapped;
  if (image.channels == 3) cv::cvtColor(wrapped, gray, cv::COLOR_BGR2GRAY);

  std::vector<cv::KeyPoint> keypoints;
  impl_->orb->detect(gray, keypoints);
  for (cv::KeyPoint& kp : keypoints) kp.angle = 0.0f;  // upright rBRIEF
  cv::Mat descriptors;
  if (!keypoints.empty()) impl_->orb->compute(gray, keypoints, descriptors);

  FeatureSet set;
  set.descriptors = DescriptorMatrix(DescriptorKind::kBinary, keypoints.empty() ? 32 : descriptors.cols);
  set.descriptors.Reserve(keypoints.size());
  for (size_t i = 0; i < keypoints.size(); ++i) {
    const Pixel p{keypoints[i].pt.x, keypoints[i].pt.y};
    set.pixels.push_back(p);
    set.bearings.push_back(k.PixelToBearing(p));
    set.descriptors.AppendBinary(
        {descriptors.ptr<uint8_t>(static_cast<int>(i)), static_cast<size_t>(descriptors.cols)});
  }
  return set;
}

}  // namespace evermap::vision
