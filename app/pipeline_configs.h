// The INI files of the place-recognition pipelines, read strictly into their
// options (shared by `temporal`, `places` and `experiment table1`). An empty
// path means no file: the in-code defaults.
#pragma once

#include <string>

#include "evermap/temporal/feature_place_options.h"
#include "evermap/temporal/place_feature_frames.h"
#include "evermap/temporal/temporal_options.h"

namespace evermap::app {

// ini/temporal.ini: [temporal_octree], [temporal_registration],
// [temporal_localisation].
struct TemporalConfig {
  temporal::OctreeOptions octree;
  temporal::RegistrationOptions registration;
  temporal::LocalisationOptions localisation;
};
TemporalConfig LoadTemporalConfig(const std::string& path);

// ini/places_features.ini: [places_model], [places_prediction],
// [places_matching], [places_pose], [places_image_features] and the
// optional [places_frames].
struct PlacesConfig {
  temporal::FeaturePlaceConfig places;
  temporal::ImageFrameOptions frames;
};
PlacesConfig LoadPlacesConfig(const std::string& path);

}  // namespace evermap::app
