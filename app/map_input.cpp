#include "map_input.h"

#include <mrpt/obs/CObservationImage.h>
#include <mrpt/obs/CObservationOdometry.h>

#include <algorithm>
#include <memory>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "evermap/core/progress.h"
#include "evermap/io/rawlog_reader.h"
#include "evermap/map/hybrid_map.h"
#include "evermap/vision/observation_view.h"
#include "evermap/vision/view_shortlist.h"
#include "evermap/vision/yaw_histogram.h"

namespace evermap::app {

MapConfig LoadMapConfig(const std::string& ini_path) {
  MapConfig c;
  if (ini_path.empty()) return c;
  const config::IniFile ini = config::IniFile::Load(ini_path);
  c.pipeline = map::PipelineOptionsFromIni(ini);
  if (auto s = ini.OptionalSection("vision_camera"))
    c.camera = vision::EquirectCamera::FromConfig(*s);
  if (auto s = ini.OptionalSection("vision_features")) {
    c.features = config::LoadOptions<vision::FeatureOptions>(*s);
  }
  // Sections of ini/vision.ini the map commands do not use: validated, so
  // that file can be passed as it is.
  if (auto s = ini.OptionalSection("vision_yaw_histogram")) {
    config::LoadOptions<vision::YawHistogramOptions>(*s);
  }
  if (auto s = ini.OptionalSection("vision_shortlist"))
    config::LoadOptions<vision::ShortlistOptions>(*s);
  ini.ExpectAllConsumed();
  return c;
}

KeyframeRead ReadKeyframes(const std::string& rawlog, const std::string& label,
                           std::optional<vision::EquirectCamera> camera,
                           const vision::FeatureOptions& features, bool need_odometry,
                           AppContext& ctx) {
  KeyframeRead out;
  vision::FeatureExtractor extractor(features);
  std::optional<evermap::Pose2D> odometry;
  ProgressLine progress("reading " + rawlog, 0, ctx.ShowProgress(), " panoramas");
  io::ReadObservations(
      rawlog, io::RawlogScanOptions{},
      [&](uint64_t, const std::shared_ptr<mrpt::obs::CObservation>& obs) {
        ++out.observations;
        if (const auto* o = dynamic_cast<const mrpt::obs::CObservationOdometry*>(obs.get())) {
          odometry = evermap::Pose2D{o->odometry.x(), o->odometry.y(), o->odometry.phi()};
          return;
        }
        const auto* img = dynamic_cast<const mrpt::obs::CObservationImage*>(obs.get());
        if (img == nullptr || obs->sensorLabel != label) return;
        ++out.panoramas;
        if (!odometry && need_odometry) {
          ++out.without_odometry;
          return;
        }
        if (!camera) {
          const int w = static_cast<int>(img->image.getWidth());
          const int h = static_cast<int>(img->image.getHeight());
          if (w < 8 || h < 4) {
            throw DataError(rawlog + ": panorama of " + std::to_string(w) + " x " +
                            std::to_string(h) + " is too small");
          }
          camera = h <= w / 2 ? vision::EquirectCamera::SquarePixels(w, h)
                              : vision::EquirectCamera::FullSphere(w, h);
        }
        map::Keyframe k;
        k.stamp = obs->timestamp.time_since_epoch().count();
        k.odometry = odometry.value_or(evermap::Pose2D{});
        try {
          k.view = vision::ViewFromObservation(*img, *camera, extractor);
        } catch (const DataError& e) {
          throw DataError(rawlog + ": " + e.what());
        }
        out.keyframes.push_back(std::move(k));
        progress.Update(out.keyframes.size());
      });
  progress.Finish();
  if (out.without_odometry > 0) {
    ctx.logger.Warn(rawlog + ": " + std::to_string(out.without_odometry) +
                    " panoramas before the first odometry were skipped");
  }
  // Rawlogs are in time order in practice; the pipelines need it.
  std::stable_sort(
      out.keyframes.begin(), out.keyframes.end(),
      [](const map::Keyframe& a, const map::Keyframe& b) { return a.stamp < b.stamp; });
  return out;
}

vision::EquirectCamera MapCamera(const map::HybridMap& map, const std::string& map_path) {
  if (map.nodes.empty()) throw DataError(map_path + ": the map has no nodes");
  return map.nodes.begin()->second.static_view.camera();
}

}  // namespace evermap::app
