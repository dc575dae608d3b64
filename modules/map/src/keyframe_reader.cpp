#include "evermap/map/keyframe_reader.h"

#include <mrpt/obs/CObservationImage.h>

#include <algorithm>

#include "evermap/core/error.h"
#include "evermap/io/observation_source.h"
#include "evermap/vision/observation_view.h"

namespace evermap::map {
namespace {

vision::EquirectCamera CameraOf(const mrpt::obs::CObservationImage& img, const std::string& source) {
  const int w = static_cast<int>(img.image.getWidth());
  const int h = static_cast<int>(img.image.getHeight());
  if (w < 8 || h < 4) {
    throw DataError(source + ": panorama of " + std::to_string(w) + " x " + std::to_string(h) +
                    " is too small");
  }
  return h <= w / 2 ? vision::EquirectCamera::SquarePixels(w, h) : vision::EquirectCamera::FullSphere(w, h);
}

}  // namespace

KeyframeRead ReadKeyframes(io::ObservationSource& source, const KeyframeReadOptions& options,
                           const std::function<void(uint64_t)>& progress) {
  KeyframeRead out;
  std::optional<vision::EquirectCamera> camera = options.camera;
  vision::FeatureExtractor extractor(options.features);
  out.source = source.Run([&](const io::SourceItem& item) {
    ++out.observations;
    const auto* img = dynamic_cast<const mrpt::obs::CObservationImage*>(item.observation);
    if (img == nullptr || img->sensorLabel != options.label) return;
    ++out.panoramas;
    if (!item.odometry && options.need_odometry) {
      ++out.without_odometry;
      return;
    }
    if (!camera) camera = CameraOf(*img, source.Name());
    Keyframe k;
    k.stamp = img->timestamp.time_since_epoch().count();
    k.odometry = item.odometry.value_or(Pose2D{});
    try {
      k.view = vision::ViewFromObservation(*img, *camera, extractor);
    } catch (const DataError& e) {
      throw DataError(source.Name() + ": " + e.what());
    }
    out.keyframes.push_back(std::move(k));
    if (progress) progress(out.keyframes.size());
  });
  // Rawlogs are in time order in practice; the pipelines need it.
  std::stable_sort(out.keyframes.begin(), out.keyframes.end(),
                   [](const Keyframe& a, const Keyframe& b) { return a.stamp < b.stamp; });
  return out;
}

}  // namespace evermap::map
