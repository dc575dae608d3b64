// The simulator on the shipped office world (ini/worlds/office.ini): what
// one patrol visit costs, piece by piece — the scene at a time, building its
// renderer, the panorama and the RGB-D frame from a route node.
#include <benchmark/benchmark.h>

#include <string>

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

}  // namespace

