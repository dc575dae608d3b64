// The simulator's ray caster on a realistic office of ~1500 textured boxes
// (a 24 x 14 m open-plan floor: walls, windows, posters, pillars, 80 desks
// with monitors, chairs and pedestals, book shelves, cabinets, plants,
// parcels, 40 ceiling lamps): scene build, one 1024 x 320 panorama, its
// object ids, one 320 x 240 RGB-D frame, one 360-ray laser scan.
// Targets (one core): panorama <= 25 ms, RGB-D <= 5 ms.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "evermap/sim/renderer.h"

namespace {

using namespace evermap::sim;

class OfficeBuilder {
 public:
  void Add(double x, double y, double z, double hx, double hy, double hz, Texture t, Eigen::Vector3f albedo,
           double yaw = 0.0) {
    Box b;
    b.centre = {x, y, z};
    b.half_size = {hx, hy, hz};
    b.yaw = yaw;
    b.material = Material{t, albedo, static_cast<std::uint32_t>(scene.boxes.size() * 2654435761U), 0.1f};
    b.object_id = static_cast<std::uint32_t>(scene.boxes.size());
    scene.boxes.push_back(b);
  }
  Scene scene;
};

Scene Office() {
  OfficeBuilder o;
  const Eigen::Vector3f paint(0.8f, 0.78f, 0.72f), wood(0.45f, 0.3f, 0.15f), metal(0.5f, 0.5f, 0.52f);
  const double W = 12, D = 7, H = 2.8;  // half extents of the floor, height
  o.Add(0, 0, -0.05, W, D, 0.05, Texture::kCarpet, {0.25f, 0.27f, 0.32f});
  o.Add(0, 0, H + 0.05, W, D, 0.05, Texture::kCeiling, {0.85f, 0.85f, 0.82f});
  o.Add(W + 0.1, 0, H / 2, 0.1, D, H / 2, Texture::kPaint, paint);
  o.Add(-W - 0.1, 0, H / 2, 0.1, D, H / 2, Texture::kPaint, paint);
  o.Add(0, D + 0.1, H / 2, W, 0.1, H / 2, Texture::kPaint, {0.7f, 0.72f, 0.6f});
  o.Add(0, -D - 0.1, H / 2, W, 0.1, H / 2, Texture::kPaint, paint);
  for (int i = 0; i < 12; ++i) o.Add(-11 + 2 * i, -D + 0.02, 1.5, 0.8, 0.02, 0.8, Texture::kWindow, {0.9f, 0.9f, 0.9f});
  for (int i = 0; i < 6; ++i) o.Add(-10 + 4 * i, 0, H / 2, 0.25, 0.25, H / 2, Texture::kPaint, paint);  // pillars
  for (int i = 0; i < 20; ++i) {  // posters on the north and end walls
    o.Add(-11 + 1.15 * i, D - 0.01, 1.6, 0.3, 0.01, 0.4, Texture::kPoster, {0.9f, 0.9f, 0.85f});
  }
  for (int i = 0; i < 10; ++i) {
    o.Add(W - 0.01, -6 + 1.3 * i, 1.5, 0.01, 0.35, 0.45, Texture::kPoster, {0.3f, 0.4f, 0.6f});
    o.Add(-W + 0.01, -6 + 1.3 * i, 1.5, 0.01, 0.35, 0.45, Texture::kPoster, {0.8f, 0.7f, 0.5f});
  }
  for (int i = 0; i < 24; ++i) o.Add(-11.5 + i, D - 0.25, 0.95, 0.45, 0.2, 0.95, Texture::kBooks, wood);  // shelves
  for (int r = 0; r < 8; ++r) {  // 8 x 10 desks
    for (int c = 0; c < 10; ++c) {
      const double x = -10.5 + 2.3 * c, y = -5.2 + 1.45 * r, f = (r % 2) ? -1.0 : 1.0;
      o.Add(x, y, 0.73, 0.7, 0.4, 0.02, Texture::kWood, wood);
      o.Add(x - 0.65, y, 0.36, 0.02, 0.38, 0.36, Texture::kWood, wood);
      o.Add(x + 0.65, y, 0.36, 0.02, 0.38, 0.36, Texture::kWood, wood);
      o.Add(x, y + 0.25 * f, 0.98, 0.28, 0.02, 0.17, Texture::kScreen, {0.1f, 0.2f, 0.5f});
      o.Add(x, y + 0.28 * f, 0.78, 0.05, 0.02, 0.05, Texture::kMetal, metal);
      o.Add(x, y - 0.05 * f, 0.76, 0.22, 0.08, 0.01, Texture::kPlain, {0.1f, 0.1f, 0.1f});
      o.Add(x + 0.45, y - 0.1 * f, 0.755, 0.1, 0.15, 0.005, Texture::kPlain, {0.9f, 0.9f, 0.88f}, 0.2);
      o.Add(x + 0.45, y + 0.1, 0.3, 0.2, 0.25, 0.3, Texture::kMetal, metal);
      o.Add(x, y - 0.6 * f, 0.45, 0.24, 0.24, 0.05, Texture::kFabric, {0.1f, 0.2f, 0.45f}, 0.1 * c);
      o.Add(x, y - 0.82 * f, 0.8, 0.22, 0.03, 0.3, Texture::kFabric, {0.1f, 0.2f, 0.45f}, 0.1 * c);
      o.Add(x, y - 0.6 * f, 0.2, 0.04, 0.04, 0.2, Texture::kMetal, metal);
      o.Add(x, y - 0.6 * f, 0.02, 0.3, 0.3, 0.02, Texture::kMetal, metal, 0.3 * r);
      o.Add(x - 0.45, y + 0.1, 0.85, 0.12, 0.1, 0.1, Texture::kCardboard, {0.5f, 0.35f, 0.18f}, 0.4);
      o.Add(x - 0.35, y - 0.15, 0.79, 0.04, 0.04, 0.05, Texture::kPlain, {0.7f, 0.1f, 0.1f});
      o.Add(x + 0.2, y + 0.1, 0.77, 0.12, 0.08, 0.03, Texture::kBooks, wood);
    }
  }
  for (int i = 0; i < 20; ++i) {  // cabinets and plants along the window wall
    o.Add(-11.2 + 1.15 * i, -6.6, 0.6, 0.25, 0.25, 0.6, Texture::kMetal, metal);
    o.Add(-10.6 + 1.15 * i, -6.6, 0.2, 0.15, 0.15, 0.2, Texture::kPlain, {0.4f, 0.2f, 0.1f});
    o.Add(-10.6 + 1.15 * i, -6.6, 0.8, 0.25, 0.25, 0.4, Texture::kFoliage, {0.15f, 0.45f, 0.1f});
  }
  for (int i = 0; i < 60; ++i) {  // parcels stacked near the walls
    o.Add(-11.5 + 0.38 * i, 6.2 - 0.4 * (i % 3), 0.15, 0.15, 0.12, 0.15, Texture::kCardboard,
          {0.5f, 0.35f, 0.18f}, 0.1 * (i % 5));
  }
  for (int r = 0; r < 5; ++r) {
    for (int c = 0; c < 8; ++c) {
      const double x = -10.5 + 3 * c, y = -6 + 3 * r;
      o.Add(x, y, H - 0.02, 0.3, 0.3, 0.02, Texture::kPlain, {1.0f, 1.0f, 0.95f});
      o.scene.lighting.lamp_positions.push_back({x, y, H - 0.1});
    }
  }
  while (o.scene.boxes.size() < 1500) {  // clutter on the desks: books, mugs
    const auto k = static_cast<double>(o.scene.boxes.size());
    o.Add(-11 + std::fmod(k * 0.37, 22.0), -5 + std::fmod(k * 0.71, 11.0), 0.8, 0.05, 0.04, 0.05,
          Texture::kBooks, wood, k);
  }
  o.scene.lighting.daylight = 0.7f;
  o.scene.lighting.lamps = 1.0f;
  return o.scene;
}

const Scene& TheOffice() {
  static const Scene scene = Office();
  return scene;
}

Eigen::Isometry3d Eye(int frame) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translate(Eigen::Vector3d(-3.0 + 0.05 * (frame % 40), 0.6, 1.2));
  p.rotate(Eigen::AngleAxisd(0.1 * frame, Eigen::Vector3d::UnitZ()));
  return p;
}

void BM_BuildScene(benchmark::State& state) {
  for (auto _ : state) {
    Renderer r(TheOffice());
    benchmark::DoNotOptimize(&r);
  }
  state.counters["boxes"] = static_cast<double>(TheOffice().boxes.size());
}
BENCHMARK(BM_BuildScene)->Unit(benchmark::kMillisecond);

void BM_Panorama(benchmark::State& state) {
  const Renderer r(TheOffice());
  const auto cam = evermap::vision::EquirectCamera::SquarePixels(1024, 320);
  int frame = 0;
  for (auto _ : state) benchmark::DoNotOptimize(r.RenderPanorama(Eye(frame++), cam).data);
}
BENCHMARK(BM_Panorama)->Unit(benchmark::kMillisecond);

void BM_PanoramaIds(benchmark::State& state) {
  const Renderer r(TheOffice());
  const auto cam = evermap::vision::EquirectCamera::SquarePixels(1024, 320);
  int frame = 0;
  for (auto _ : state) benchmark::DoNotOptimize(r.RenderPanoramaIds(Eye(frame++), cam).data);
}
BENCHMARK(BM_PanoramaIds)->Unit(benchmark::kMillisecond);

void BM_Rgbd(benchmark::State& state) {
  const Renderer r(TheOffice());
  int frame = 0;
  for (auto _ : state) benchmark::DoNotOptimize(r.RenderRgbd(Eye(frame++), PinholeCamera{}, 6.0).depth.data);
}
BENCHMARK(BM_Rgbd)->Unit(benchmark::kMillisecond);

void BM_LaserScan360(benchmark::State& state) {
  const Renderer r(TheOffice());
  std::vector<Ray> rays;
  for (int i = 0; i < 360; ++i) {
    const double a = i * std::numbers::pi / 180;
    rays.push_back({{-3.0, 0.6, 0.3}, {std::cos(a), std::sin(a), 0.0}});
  }
  for (auto _ : state) benchmark::DoNotOptimize(r.Cast(rays, 20.0).data());
}
BENCHMARK(BM_LaserScan360)->Unit(benchmark::kMicrosecond);

}  // namespace
