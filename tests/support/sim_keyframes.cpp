#include "sim_keyframes.h"

#include <mrpt/obs/CObservationImage.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRobotPose.h>

#include <optional>

#include "evermap/io/rawlog_reader.h"
#include "evermap/sim/recorder.h"
#include "evermap/sim/rig_options.h"
#include "evermap/sim/world.h"
#include "evermap/vision/observation_view.h"
#include "test_files.h"

namespace evermap::map::testing {

namespace {

// Turns an observation stream into keyframes (the same association as the
// CLI's adapter: the latest odometry at each panorama).
class Collector {
 public:
  Collector() : extractor_(SimFeatures()), camera_(SimCamera()) {}
  void Add(const mrpt::obs::CObservation& obs) {
    if (const auto* o = dynamic_cast<const mrpt::obs::CObservationOdometry*>(&obs)) {
      odometry_ = Pose2D{o->odometry.x(), o->odometry.y(), o->odometry.phi()};
    } else if (const auto* g = dynamic_cast<const mrpt::obs::CObservationRobotPose*>(&obs)) {
      truth_ = Pose2D{g->pose.mean.x(), g->pose.mean.y(), g->pose.mean.yaw()};
    } else if (const auto* img = dynamic_cast<const mrpt::obs::CObservationImage*>(&obs)) {
      if (obs.sensorLabel != "PANO" || !odometry_ || !truth_) return;
      Keyframe k;
      k.stamp = obs.timestamp.time_since_epoch().count();
      k.odometry = *odometry_;
      k.view = vision::ViewFromObservation(*img, camera_, extractor_);
      run_.keyframes.push_back(std::move(k));
      run_.truth.push_back(*truth_);
    }
  }
  SimRun Take() { return std::move(run_); }

 private:
  vision::FeatureExtractor extractor_;
  vision::EquirectCamera camera_;
  std::optional<Pose2D> odometry_;
  std::optional<Pose2D> truth_;
  SimRun run_;
};

class CollectorSink : public sim::ObservationSink {
 public:
  explicit CollectorSink(Collector& c) : c_(c) {}
  void Add(const mrpt::obs::CObservation& obs) override { c_.Add(obs); }

 private:
  Collector& c_;
};

}  // namespace

vision::EquirectCamera SimCamera() { return sim::PanoramaOptions{}.Camera(); }

vision::FeatureOptions SimFeatures() { return vision::FeatureOptions{}; }

std::map<int, Pose2D> NodeTruePoses(const HybridMap& map, const SimRun& teach) {
  std::map<int, Pose2D> poses;
  for (const auto& [id, node] : map.nodes) {
    for (size_t k = 0; k < teach.keyframes.size(); ++k) {
      if (teach.keyframes[k].stamp == node.created) poses[static_cast<int>(id)] = teach.truth[k];
    }
  }
  return poses;
}

SimRun ReadSimRawlog(const std::string& path) {
  Collector c;
  io::ReadObservations(
      path, io::RawlogScanOptions{},
      [&](uint64_t, const std::shared_ptr<mrpt::obs::CObservation>& obs) { c.Add(*obs); });
  return c.Take();
}

SimRun RecordRouteDays(Ticks start, int days) {
  const sim::World world =
      sim::World::Load((evermap::testing::SourceDir() / "ini" / "worlds" / "office.ini").string());
  sim::RecordOptions options;
  options.panorama_period_s = 1.5;
  options.sonar_period_s = 0.0;
  Collector c;
  CollectorSink sink(c);
  sim::Record(world, sim::RigOptions{}, options, {sim::Scenario::kRoute, start, days}, sink);
  return c.Take();
}

}  // namespace evermap::map::testing
