// Keyframes from an observation source: the edge between observations and
// the map pipelines (teach, daily update, localisation), which never see
// sensor observations. A keyframe is a panorama (CObservationImage with the
// configured label) turned into a spherical view, with the source's odometry
// pose at that time (io/observation_source.h: one odometry policy for
// odometry observations and action increments alike).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "evermap/io/observation_source.h"
#include "evermap/map/keyframe.h"
#include "evermap/vision/equirect_camera.h"
#include "evermap/vision/features.h"

namespace evermap::map {

struct KeyframeReadOptions {
  std::string label = "PANO";  // sensor label of the panoramas
  // The camera model; nullopt = from the first image (square pixels when
  // H <= W / 2, else the full sphere).
  std::optional<vision::EquirectCamera> camera;
  vision::FeatureOptions features;
  // Panoramas before the first odometry are skipped (else they get the zero pose).
  bool need_odometry = true;
};

struct KeyframeRead {
  std::vector<Keyframe> keyframes;  // in time order
  uint64_t observations = 0;        // delivered by the source (ground truth excluded)
  uint64_t panoramas = 0;
  uint64_t without_odometry = 0;    // panoramas before the first odometry
  io::SourceStats source;  // what the source delivered (odometry kind used, ignored)
};

// Runs the source once. `progress` (may be empty) gets the keyframe count.
// DataError naming the source for a panorama too small to be one or one
// that has no features to extract; the source's own errors propagate.
KeyframeRead ReadKeyframes(io::ObservationSource& source, const KeyframeReadOptions& options,
                           const std::function<void(uint64_t)>& progress = {});

}  // namespace evermap::map
