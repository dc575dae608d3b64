// The simulator on the shipped office world (ini/worlds/office.ini): what
// one patrol visit costs, piece by piece — the scene at a time, building its
// renderer, the panorama and the RGB-D frame from a route node (and, as the
// cost varies with what the camera sees, the mean over all route nodes).
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "evermap/core/time.h"
#include "evermap/sim/environment.h"
#include "evermap/sim/renderer.h"
#include "evermap/sim/rig_options.h"
#include "evermap/sim/world.h"

namespace {

using evermap::sim::World;

const World& Office() {
  static const World world = World::Load(std::string(EVERMAP_SOURCE_DIR) + "/ini/worlds/office.ini");
  return world;
}

const evermap::Ticks kTuesdayMorning = evermap::ParseIsoUtc("2026-11-03T10:00");

void BM_OfficeSceneAt(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(Office().SceneAt(kTuesdayMorning));
  state.counters["boxes"] = static_cast<double>(Office().SceneAt(kTuesdayMorning).boxes.size());
}
BENCHMARK(BM_OfficeSceneAt)->Unit(benchmark::kMicrosecond);

void BM_OfficeRendererBuild(benchmark::State& state) {
  const auto scene = Office().SceneAt(kTuesdayMorning);
  for (auto _ : state) evermap::sim::Renderer renderer(scene);
}
BENCHMARK(BM_OfficeRendererBuild)->Unit(benchmark::kMillisecond);

// Camera at the first route node, 1.2 m up, facing along the route.
Eigen::Isometry3d NodePose(double height_m) {
  const auto& node = Office().route().front();
  return evermap::sim::MountPose({node.xy.x(), node.xy.y(), 0.0}, 0.0, height_m);
}

void BM_OfficePanorama(benchmark::State& state) {
  const evermap::sim::Renderer renderer(Office().SceneAt(kTuesdayMorning));
  const evermap::sim::PanoramaOptions pano;
  const auto camera = pano.Camera();
  const auto pose = NodePose(pano.mount_height_m);
  for (auto _ : state) benchmark::DoNotOptimize(renderer.RenderPanorama(pose, camera));
}
BENCHMARK(BM_OfficePanorama)->Unit(benchmark::kMillisecond);

void BM_OfficeRgbd(benchmark::State& state) {
  const evermap::sim::Renderer renderer(Office().SceneAt(kTuesdayMorning));
  const evermap::sim::RgbdOptions rgbd;
  const auto pose = NodePose(rgbd.mount_height_m);
  for (auto _ : state) benchmark::DoNotOptimize(renderer.RenderRgbd(pose, rgbd.camera, rgbd.max_range_m));
}
BENCHMARK(BM_OfficeRgbd)->Unit(benchmark::kMillisecond);

// Camera at every route node, facing the next node: the frames of a route.
std::vector<Eigen::Isometry3d> RoutePoses(double height_m) {
  const auto& route = Office().route();
  std::vector<Eigen::Isometry3d> poses;
  for (std::size_t i = 0; i < route.size(); ++i) {
    const Eigen::Vector2d step = route[(i + 1) % route.size()].xy - route[i].xy;
    const double yaw = std::atan2(step.y(), step.x());
    poses.push_back(evermap::sim::MountPose({route[i].xy.x(), route[i].xy.y(), yaw}, 0.0, height_m));
  }
  return poses;
}

// One frame per iteration, cycling through the route's poses.
void BM_OfficeRgbdRoute(benchmark::State& state) {
  const evermap::sim::Renderer renderer(Office().SceneAt(kTuesdayMorning));
  const evermap::sim::RgbdOptions rgbd;
  const auto poses = RoutePoses(rgbd.mount_height_m);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(renderer.RenderRgbd(poses[i], rgbd.camera, rgbd.max_range_m));
    i = (i + 1) % poses.size();
  }
}
BENCHMARK(BM_OfficeRgbdRoute)->Unit(benchmark::kMillisecond);

void BM_OfficePanoramaRoute(benchmark::State& state) {
  const evermap::sim::Renderer renderer(Office().SceneAt(kTuesdayMorning));
  const evermap::sim::PanoramaOptions pano;
  const auto camera = pano.Camera();
  const auto poses = RoutePoses(pano.mount_height_m);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(renderer.RenderPanorama(poses[i], camera));
    i = (i + 1) % poses.size();
  }
}
BENCHMARK(BM_OfficePanoramaRoute)->Unit(benchmark::kMillisecond);

}  // namespace

