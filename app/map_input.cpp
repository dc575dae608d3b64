#include "map_input.h"

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "evermap/core/options_file.h"
#include "evermap/core/progress.h"
#include "evermap/io/observation_source.h"
#include "evermap/map/hybrid_map.h"
#include "evermap/vision/view_shortlist.h"
#include "evermap/vision/yaw_histogram.h"

namespace evermap::app {

MapConfig LoadMapConfig(const std::string& ini_path) {
  MapConfig c;
  config::OptionsFile file(ini_path);
  if (file.ini()) c.pipeline = map::PipelineOptionsFromIni(*file.ini());
  file.Read("vision_camera", [&](const config::IniSection& s) { c.camera = vision::EquirectCamera::FromConfig(s); })
      .Read("vision_features", c.features)
      // Sections of ini/vision.ini for the pairwise vision commands.
      .Accept<vision::YawHistogramOptions>("vision_yaw_histogram")
      .Accept<vision::ShortlistOptions>("vision_shortlist")
      .Finish();
  return c;
}

map::KeyframeRead ReadKeyframes(io::ObservationSource& source, const std::string& label,
                                std::optional<vision::EquirectCamera> camera,
                                const vision::FeatureOptions& features, bool need_odometry, AppContext& ctx) {
  map::KeyframeReadOptions options;
  options.label = label;
  options.camera = std::move(camera);
  options.features = features;
  options.need_odometry = need_odometry;
  ProgressLine progress("reading " + source.Name(), 0, ctx.ShowProgress(), " panoramas");
  map::KeyframeRead read = map::ReadKeyframes(source, options, [&](uint64_t n) { progress.Update(n); });
  progress.Finish();
  if (read.source.odometry_ignored > 0) {
    ctx.logger.Warn(source.Name() + ": odometry from " + io::OdometryPolicyName(read.source.used) + "; " +
                    std::to_string(read.source.odometry_ignored) +
                    " odometry readings of the other kind were ignored (choose with --odometry)");
  }
  if (read.without_odometry > 0) {
    ctx.logger.Warn(source.Name() + ": " + std::to_string(read.without_odometry) +
                    " panoramas before the first odometry were skipped");
  }
  return read;
}

vision::EquirectCamera MapCamera(const map::HybridMap& map, const std::string& map_path) {
  if (map.nodes.empty()) throw DataError(map_path + ": the map has no nodes");
  return map.nodes.begin()->second.static_view.camera();
}

}  // namespace evermap::app
