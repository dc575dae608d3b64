#include "evermap/temporal/place_feature_frames.h"

#include <mrpt/img/CImage.h>
#include <mrpt/img/TCamera.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/obs/CObservationImage.h>
#include <opencv2/core.hpp>

#include <cmath>
#include <cstring>
#include <exception>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/option_table.h"
#include "evermap/core/options.h"
#include "evermap/io/observation_source.h"

namespace evermap::temporal {

namespace {

const config::OptionTable<ImageFrameOptions>& FrameTable() {
  using O = ImageFrameOptions;
  static const config::OptionTable<O> table = {
      config::Text("image_label", &O::image_label),
      config::Text("sensor", &O::sensor),
      config::Number("place_radius_m", &O::place_radius_m, config::Range::Positive()),
  };
  return table;
}

// The image as packed 8-bit rows with the camera's intrinsics.
PlaceImage ImageOf(const mrpt::img::CImage& source, const mrpt::img::TCamera& params, const std::string& label,
                   Ticks stamp) {
  const std::string where = "image of \"" + label + "\"";
  cv::Mat m;
  try {
    source.forceLoad();  // no-op unless externally stored
    m = source.asCvMatRef();
  } catch (const std::exception& e) {
    throw DataError(where + ": cannot load the image: " + e.what());
  }
  if (m.empty() || m.depth() != CV_8U || (m.channels() != 1 && m.channels() != 3)) {
    throw DataError(where + ": expected a non-empty 8-bit grey or colour image, got " + std::to_string(m.cols) +
                    " x " + std::to_string(m.rows) + " with " + std::to_string(m.channels()) + " channels");
  }
  PlaceImage image;
  image.stamp = stamp;
  image.camera.width = m.cols;
  image.camera.height = m.rows;
  image.camera.fx = params.fx();
  image.camera.fy = params.fy();
  image.camera.cx = params.cx();
  image.camera.cy = params.cy();
  if (auto e = image.camera.Validate()) throw DataError(where + ": camera intrinsics: " + *e);
  if (params.ncols != 0 && params.nrows != 0 &&
      (static_cast<int>(params.ncols) != m.cols || static_cast<int>(params.nrows) != m.rows)) {
    throw DataError(where + ": the image is " + std::to_string(m.cols) + " x " + std::to_string(m.rows) +
                    " but its intrinsics are for " + std::to_string(params.ncols) + " x " +
                    std::to_string(params.nrows));
  }
  image.channels = m.channels();
  const size_t row = static_cast<size_t>(m.cols) * static_cast<size_t>(m.channels());
  image.pixels.resize(row * static_cast<size_t>(m.rows));
  for (int y = 0; y < m.rows; ++y) std::memcpy(image.pixels.data() + row * static_cast<size_t>(y), m.ptr(y), row);
  return image;
}

}  // namespace

ImageFrameOptions ImageFrameOptions::FromConfig(const config::IniSection& s) {
  return config::ReadOptions(s, FrameTable());
}

std::optional<std::string> ImageFrameOptions::Validate() const {
  return config::ValidateOptions(*this, FrameTable()).Error();
}

std::optional<ImageFrame> ImageFrameOf(const mrpt::obs::CObservation& obs, const std::optional<Pose2D>& odometry,
                                       const ImageFrameOptions& options) {
  if (!options.sensor.empty() && obs.sensorLabel != options.sensor) return std::nullopt;
  const Ticks stamp = obs.timestamp.time_since_epoch().count();
  ImageFrame f;
  if (const auto* rgbd = dynamic_cast<const mrpt::obs::CObservation3DRangeScan*>(&obs)) {
    if (!rgbd->hasIntensityImage) return std::nullopt;
    f.image = ImageOf(rgbd->intensityImage, rgbd->cameraParamsIntensity, obs.sensorLabel, stamp);
  } else if (const auto* img = dynamic_cast<const mrpt::obs::CObservationImage*>(&obs)) {
    if (options.image_label.empty() || obs.sensorLabel != options.image_label) return std::nullopt;
    f.image = ImageOf(img->image, img->cameraParams, obs.sensorLabel, stamp);
  } else {
    return std::nullopt;
  }
  f.sensor_label = obs.sensorLabel;
  f.odometry = odometry;
  return f;
}

uint64_t ReadImageFrames(io::ObservationSource& source, const ImageFrameOptions& options,
                         const std::function<void(const ImageFrame&)>& on_frame) {
  uint64_t frames = 0;
  source.Run([&](const io::SourceItem& item) {
    if (auto f = ImageFrameOf(*item.observation, item.odometry, options)) {
      ++frames;
      on_frame(*f);
    }
  });
  return frames;
}

FrameFeatures::FrameFeatures(vision::PinholeFeatureOptions options) : options_(std::move(options)) {
  config::ThrowIfInvalid(options_, "places_image_features");
}

FrameFeatures::~FrameFeatures() = default;

vision::FeatureSet FrameFeatures::Extract(const ImageFrame& frame) {
  vision::PinholeFeatureExtractor* extractor = nullptr;
  for (const auto& e : extractors_) {
    if (e->camera() == frame.image.camera) extractor = e.get();
  }
  if (extractor == nullptr) {
    extractors_.push_back(std::make_unique<vision::PinholeFeatureExtractor>(options_, frame.image.camera));
    extractor = extractors_.back().get();
  }
  try {
    return extractor->Extract(frame.image.view());
  } catch (const DataError& e) {
    throw DataError("image of \"" + frame.sensor_label + "\": " + e.what());
  }
}

FeaturePlaceBuilder::FeaturePlaceBuilder(std::vector<PlaceDef> places, FeaturePlaceConfig config,
                                         ImageFrameOptions frames)
    : map_(std::move(config)), frames_(std::move(frames)), features_(map_.config().image_features) {
  config::ThrowIfInvalid(frames_, "places_frames");
  if (places.empty()) throw ConfigError("feature places: no places");
  for (const PlaceDef& p : places) map_.AddPlace(p);
  defs_ = std::move(places);
  last_.resize(defs_.size());
}

ImageFrameOutcome FeaturePlaceBuilder::Add(const ImageFrame& frame) {
  ImageFrameOutcome out;
  if (!frame.odometry) return out;
  out.place = NearestPlaceWithin(defs_, *frame.odometry, frames_.place_radius_m);
  if (out.place < 0) return out;
  const size_t place = static_cast<size_t>(out.place);
  const vision::FeatureSet features = features_.Extract(frame);
  out.summary = map_.AddObservation(place, frame.stamp(), features);
  last_[place] = frame.image;
  last_[place]->place = defs_[place].name;
  return out;
}

FeaturePlaceFile FeaturePlaceBuilder::Finish() {
  map_.Fit();
  FeaturePlaceFile file{map_, {}};
  for (const auto& image : last_) {
    if (image) file.images.push_back(*image);
  }
  return file;
}

}  // namespace evermap::temporal
