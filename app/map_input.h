// The edge between rawlogs and the map commands: their configuration (one INI
// file: the map sections plus the vision sections) and their keyframes.
#pragma once

#include <optional>
#include <string>

#include "app_context.h"
#include "evermap/map/keyframe_reader.h"
#include "evermap/map/map_options.h"
#include "evermap/vision/equirect_camera.h"
#include "evermap/vision/features.h"

namespace evermap::map {
struct HybridMap;
}
namespace evermap::io {
class ObservationSource;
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

// Keyframes of the panoramas labelled `label` of `source` (map/keyframe_reader.h),
// with a progress line and a warning for panoramas skipped before the first
// odometry. DataError / IoError name the source.
map::KeyframeRead ReadKeyframes(io::ObservationSource& source, const std::string& label,
                                std::optional<vision::EquirectCamera> camera,
                                const vision::FeatureOptions& features, bool need_odometry, AppContext& ctx);

// The camera of a map's views; DataError if the map has no nodes.
vision::EquirectCamera MapCamera(const map::HybridMap& map, const std::string& map_path);

}  // namespace evermap::app
