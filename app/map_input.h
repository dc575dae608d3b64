// The edge between rawlogs and the map pipelines: configuration of the map
// commands (one INI file: the map sections plus the vision sections) and
// keyframes from a rawlog (PANO CObservationImage + the latest
// CObservationOdometry). The pipelines never see observations.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app_context.h"
#include "evermap/map/keyframe.h"
#include "evermap/map/map_options.h"
#include "evermap/vision/equirect_camera.h"
#include "evermap/vision/features.h"

namespace evermap::map {
struct HybridMap;
}

namespace evermap::app {

struct MapConfig {
  map::PipelineOptions pipeline;
  std::optional<vision::EquirectCamera> camera;  // [vision_camera]
  vision::FeatureOptions features;               // [vision_features]
};

// In-code defaults when `ini_path` is empty; otherwise every section of the
// file is read strictly ([map_*], [memory], [vision_*]; unknown sections or
// keys are a ConfigError naming them).
MapConfig LoadMapConfig(const std::string& ini_path);

struct KeyframeRead {
  std::vector<map::Keyframe> keyframes;
  uint64_t observations = 0;
  uint64_t panoramas = 0;
  uint64_t without_odometry = 0;  // panoramas before the first odometry
};

// Reads the panoramas labelled `label` of `rawlog` with their latest
// odometry. `camera`: the model to use; nullopt = from the first image (square pixels when H <= W /
// 2, else the full sphere). `need_odometry`: panoramas before the first odometry are skipped (else
// they get the zero pose). DataError / IoError name the file.
KeyframeRead ReadKeyframes(const std::string& rawlog, const std::string& label,
                           std::optional<vision::EquirectCamera> camera,
                           const vision::FeatureOptions& features, bool need_odometry,
                           AppContext& ctx);

// The camera of a map's views; DataError if the map has no nodes.
vision::EquirectCamera MapCamera(const map::HybridMap& map, const std::string& map_path);

}  // namespace evermap::app
