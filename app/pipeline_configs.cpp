#include "pipeline_configs.h"

#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "evermap/core/options_file.h"

namespace evermap::app {

TemporalConfig LoadTemporalConfig(const std::string& path) {
  TemporalConfig c;
  config::OptionsFile(path)
      .Read("temporal_octree", c.octree)
      .Read("temporal_registration", c.registration)
      .Read("temporal_localisation", c.localisation)
      .Finish();
  return c;
}

PlacesConfig LoadPlacesConfig(const std::string& path) {
  PlacesConfig c;
  if (path.empty()) return c;
  const config::IniFile ini = config::IniFile::Load(path);
  c.places = temporal::FeaturePlaceConfig::FromIni(ini);
  if (auto s = ini.OptionalSection("places_frames")) c.frames = config::LoadOptions<temporal::ImageFrameOptions>(*s);
  ini.ExpectAllConsumed();
  return c;
}

}  // namespace evermap::app
