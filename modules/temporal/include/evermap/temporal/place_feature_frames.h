// Image frames from an observation source, and the feature places built from
// them (the adapter between observation streams - rawlog files, the
// simulator, drivers - and FeaturePlaceMap, as range_frames.h is for the
// occupancy map; io/observation_source.h applies the odometry policy and
// keeps ground truth away from here).
//
// Produced frames (ImageFrameOf):
//   CObservation3DRangeScan with an intensity image: that (RGB) image, with
//     the intensity camera's intrinsics (MRPT's cameraParamsIntensity; a
//     stored image of another size than the intrinsics is a DataError);
//   CObservationImage whose sensor label is ImageFrameOptions::image_label
//     (empty: none): its image with its cameraParams, a pinhole camera. For
//     runs whose RGB-D frames carry no intensity image; a run with both
//     gives frames of both.
// Each frame carries the source's latest odometry pose. An externally
// stored image (MRPT's "external storage") is loaded first.
//
// Building (FeaturePlaceBuilder::Add), for every frame with an odometry pose:
//   1. assignment: the nearest place within place_radius_m of the odometry
//      position, as the occupancy map's builder (map_builder.h) assigns
//      range frames; frames elsewhere are skipped. Ground truth never enters;
//   2. features: upright ORB of the image (vision/pinhole_features.h) with
//      the frame's own intrinsics ([places_image_features]);
//   3. the place's FeaturePlace::AddObservation(stamp, features), and the
//      frame becomes the place's last image (for drawing predictions).
// Finish() fits every place at orders 0..max_order.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "evermap/core/pose2d.h"
#include "evermap/core/time.h"
#include "evermap/temporal/feature_place_file.h"
#include "evermap/temporal/feature_place_map.h"
#include "evermap/temporal/place_image.h"
#include "evermap/vision/pinhole_features.h"

namespace mrpt::obs {
class CObservation;
}

namespace evermap::config {
class IniSection;
}

namespace evermap::io {
class ObservationSource;
}

namespace evermap::temporal {

// Section [places_frames] of the places INI (optional; these defaults
// otherwise).
struct ImageFrameOptions {
  std::string image_label;      // CObservationImage label taken as a pinhole image ("" = none)
  std::string sensor;           // only frames of this sensor label ("" = all)
  double place_radius_m = 1.5;  // a frame belongs to the nearest place within this (as temporal)

  // Keys: image_label, sensor, place_radius_m; all optional.
  static ImageFrameOptions FromConfig(const config::IniSection& section);
  std::optional<std::string> Validate() const;
};

// One image observation.
struct ImageFrame {
  std::string sensor_label;
  std::optional<Pose2D> odometry;  // the robot's odometry pose at the frame, if known
  PlaceImage image;                // image.place is empty until assigned
  Ticks stamp() const { return image.stamp; }
};

// The frame of an image observation (rules above), nullopt for any other
// and for other sensors than options.sensor (if set).
// DataError naming the sensor label for an image that cannot be loaded, is
// not 8-bit grey/BGR, or disagrees with its intrinsics.
std::optional<ImageFrame> ImageFrameOf(const mrpt::obs::CObservation& observation,
                                       const std::optional<Pose2D>& odometry, const ImageFrameOptions& options);

// Runs the source once, calling `on_frame` for every image frame
// (ImageFrameOf) in stream order; returns their number. The source's errors
// propagate.
uint64_t ReadImageFrames(io::ObservationSource& source, const ImageFrameOptions& options,
                         const std::function<void(const ImageFrame&)>& on_frame);


// Feature extraction for frames of any intrinsics: one extractor per
// distinct camera, created on first use. Not thread-safe.
class FrameFeatures {
 public:
  explicit FrameFeatures(vision::PinholeFeatureOptions options);
  ~FrameFeatures();
  // DataError naming the sensor label if the image does not suit the camera.
  vision::FeatureSet Extract(const ImageFrame& frame);

 private:
  vision::PinholeFeatureOptions options_;
  std::vector<std::unique_ptr<vision::PinholeFeatureExtractor>> extractors_;
};

struct ImageFrameOutcome {
  int place = -1;  // index into the places; -1 if skipped (no odometry, no place near)
  FeatureObservationSummary summary;
};

class FeaturePlaceBuilder {
 public:
  // ConfigError for invalid options or no places; UsageError for duplicate
  // place names.
  FeaturePlaceBuilder(std::vector<PlaceDef> places, FeaturePlaceConfig config, ImageFrameOptions frames);

  ImageFrameOutcome Add(const ImageFrame& frame);
  // Observations per place so far.
  const FeaturePlaceMap& map() const { return map_; }
  // Fits the places and returns them with their last images.
  FeaturePlaceFile Finish();

 private:
  FeaturePlaceMap map_;
  ImageFrameOptions frames_;
  std::vector<PlaceDef> defs_;
  FrameFeatures features_;
  std::vector<std::optional<PlaceImage>> last_;
};

}  // namespace evermap::temporal
