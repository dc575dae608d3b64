// The visual navigator's hot paths (issue 14 performance targets):
//   BM_ControlStep  - one control step on a fresh panorama: its features, the
//                     relative poses to nodes k and j, and the heading of
//                     eq. 1-2 (target <= 40 ms on one core); the panorama is
//                     rendered beforehand (the camera's work, not the step's);
//   BM_RouteRun     - one closed-loop run of the route 0..9 (about 18 m) of
//                     the map taught from rawlogs/teach.rawlog, in the
//                     simulated office with MRPT's simulated clock, paper or
//                     PTG avoidance (target: a 20 m route <= 10 s wall).
#include <benchmark/benchmark.h>

#include <string>

#include <opencv2/core.hpp>

#include "evermap/eval/sim_navigation.h"
#include "evermap/io/rawlog_source.h"
#include "evermap/map/keyframe_reader.h"
#include "evermap/map/teach.h"
#include "evermap/navigation/node_measurement.h"
#include "evermap/sim/environment.h"
#include "evermap/sim/renderer.h"
#include "evermap/sim/world.h"
#include "evermap/vision/image_view.h"

namespace {

using namespace evermap;

const std::string kTeach = std::string(EVERMAP_SOURCE_DIR) + "/rawlogs/teach.rawlog";

struct Data {
  vision::EquirectCamera camera{1024, 320, -0.5235987755982988, 0.7853981633974483};
  vision::FeatureOptions features;
  map::PipelineOptions pipeline;
  map::HybridMap map;
  eval::TaughtPath taught;
  sim::World world = sim::World::Load(std::string(EVERMAP_SOURCE_DIR) + "/ini/worlds/office.ini");
  navigation::NavigationConfig config;
  Data() {
    io::RawlogSource source(kTeach);
    map::KeyframeReadOptions options;
    options.camera = camera;
    map = map::Teach(map::ReadKeyframes(source, options).keyframes, pipeline).map;
    io::RawlogSource again(kTeach);
    taught = eval::ReadTaughtPath(again, map);
  }
};

const Data& Shared() {
  static const Data data;
  return data;
}

void BM_ControlStep(benchmark::State& state) {
  const Data& d = Shared();
  // The robot 0.8 m past node 1, slightly off the line and turned by 8 deg.
  const Pose2D& n1 = d.taught.nodes.at(1);
  const sim::Scene scene = d.world.SceneAt(ParseIsoUtc("2026-11-04T15:00"));
  const sim::Renderer renderer(scene);
  const cv::Mat image = renderer.RenderPanorama(
      sim::MountPose(Eigen::Vector3d(n1.x + 0.8, n1.y + 0.1, n1.yaw + 0.14), 0.0, 1.2), d.camera);
  vision::FeatureExtractor extractor(d.features);
  const vision::SphericalView& k = d.map.nodes.at(1).static_view;
  const vision::SphericalView& j = d.map.nodes.at(2).static_view;
  double theta = 0.0;
  for (auto _ : state) {
    const vision::SphericalView view =
        extractor.Extract(vision::ImageView{image.data, image.cols, image.rows, 3, image.step}, d.camera);
    const navigation::NodeMeasurement mk =
        navigation::MeasureNode(1, k, view, d.pipeline.matching, d.pipeline.pose, 1);
    const navigation::NodeMeasurement mj =
        navigation::MeasureNode(2, j, view, d.pipeline.matching, d.pipeline.pose, 1);
    const auto h = navigation::CombineHeadings(
        mk.theta_rad ? std::optional(navigation::NodeHeading{*mk.theta_rad, double(mk.similarity)}) : std::nullopt,
        mj.theta_rad ? std::optional(navigation::NodeHeading{*mj.theta_rad, double(mj.similarity)}) : std::nullopt);
    theta = h ? h->theta_rad : 0.0;
    benchmark::DoNotOptimize(theta);
  }
  state.counters["theta_r_deg"] = theta * 180.0 / 3.141592653589793;
}
BENCHMARK(BM_ControlStep)->Unit(benchmark::kMillisecond);

void BM_RouteRun(benchmark::State& state) {
  const Data& d = Shared();
  const auto avoid = static_cast<navigation::AvoidStrategy>(state.range(0));
  const eval::NavigationSetup setup{d.map, d.pipeline, d.camera, d.features, d.config};
  eval::SimNavigationRequest request;
  request.route = navigation::ParseRoute("0..9", d.map);
  request.mode = map::ViewMode::kStatic;
  request.avoid = avoid;
  request.start = ParseIsoUtc("2026-11-04T15:00");
  request.start_pose = eval::SeededStartPose(d.taught.nodes.at(0), 1);
  eval::SimNavigationRun run;
  for (auto _ : state) {
    run = eval::RunSimNavigation(d.world, sim::RigOptions{}, sim::RecordOptions{}, setup, d.taught, request);
  }
  state.counters["length_m"] = run.metrics.length_m;
  state.counters["simulated_s"] = run.metrics.duration_s;
  state.counters["arrived"] = run.outcome == navigation::RunOutcome::kArrived ? 1 : 0;
  state.SetLabel(navigation::AvoidStrategyName(avoid));
}
BENCHMARK(BM_RouteRun)
    ->Arg(static_cast<int>(navigation::AvoidStrategy::kPaper))
    ->Arg(static_cast<int>(navigation::AvoidStrategy::kPtg))
    ->Unit(benchmark::kSecond)
    ->Iterations(2);

}  // namespace
