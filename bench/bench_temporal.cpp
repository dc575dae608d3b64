// Benchmarks of the temporal module (targets from issue 7):
//   insert one 320x240 cloud: <= 5 ms at 1 m, <= 20 ms at 10 cm;
//   predict a 1,000,000-cell map at one time: <= 20 ms;
//   a static cell costs <= 4 bytes beyond the octree node.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>

#include "evermap/spectral/spectral_array.h"
#include "evermap/temporal/place_measures.h"
#include "evermap/temporal/place_map.h"

namespace {

using namespace evermap;
using namespace evermap::temporal;

// A 320x240 depth camera at (0, 0, 1) looking along +x into a 8 x 6 x 2.8 m
// room (walls at x = 4, y = +-3, floor, ceiling), every pixel a return.
Cloud RoomCloud() {
  Cloud c;
  const double f = 160.0 / std::tan(0.5 * 58.0 * std::numbers::pi / 180.0);
  for (int v = 0; v < 240; ++v) {
    for (int u = 0; u < 320; ++u) {
      const Eigen::Vector3d d(1.0, -(u - 159.5) / f, -(v - 119.5) / f);
      double t = 4.0 / d.x();
      if (d.y() != 0) t = std::min(t, 3.0 / std::abs(d.y()));
      if (d.z() < 0) t = std::min(t, 1.0 / -d.z());
      if (d.z() > 0) t = std::min(t, 1.8 / d.z());
      const Eigen::Vector3d p = Eigen::Vector3d(0, 0, 1) + d * t;
      c.push_back(p.cast<float>());
    }
  }
  return c;
}

void BM_InsertCloud(benchmark::State& state) {
  OctreeOptions o;
  o.resolution_m = static_cast<double>(state.range(0)) / 100.0;
  o.max_range_m = 6.0;
  const Cloud cloud = RoomCloud();
  PlaceMapBuilder b({"bench", {}}, o);
  Ticks t = ParseIsoUtc("2026-11-02T00:00");
  for (auto _ : state) {
    b.Insert(t, Eigen::Vector3f(0, 0, 1), cloud);
    t += 600 * kTicksPerSecond;
  }
  state.counters["points"] = static_cast<double>(cloud.size());
  state.counters["cells"] = static_cast<double>(b.cell_count());
}
BENCHMARK(BM_InsertCloud)->Arg(100)->Arg(10)->Arg(5)->Unit(benchmark::kMillisecond);

// 1,000,000 cells, 5 % of them changing with a daily rhythm, observed
// hourly for a week, fitted at order 4; prediction of all cells at one time.
spectral::SpectralArray MillionCells() {
  OctreeOptions o;
  spectral::SpectralArrayBuilder b(1'000'000, o.Spectral());
  std::vector<spectral::StateValue> obs(1'000'000);
  std::mt19937_64 rng(3);
  std::vector<double> phase(50'000);
  for (double& p : phase) p = std::uniform_real_distribution<double>(0, 24)(rng);
  for (int h = 0; h < 7 * 24; ++h) {
    for (uint32_t i = 0; i < obs.size(); ++i) {
      const bool dynamic = i % 20 == 0;
      const double value = dynamic ? (std::fmod(h + phase[i / 20], 24.0) < 8.0 ? 1.0 : 0.0) : (i % 3 == 0 ? 1.0 : 0.0);
      obs[i] = {i, value};
    }
    b.Add(1.8e9 + 3600.0 * h, obs);
  }
  return b.Finish(4);
}

void BM_PredictMillionCells(benchmark::State& state) {
  const spectral::SpectralArray cells = MillionCells();
  std::vector<float> out(cells.size());
  double t = 1.8e9 + 7 * 86400 + 1234.0;
  for (auto _ : state) {
    cells.PredictAll(t, out);
    benchmark::DoNotOptimize(out.data());
    t += 3600;
  }
  state.counters["cells"] = static_cast<double>(cells.size());
  state.counters["dynamic"] = static_cast<double>(cells.dynamic_count());
  state.counters["bytes_per_cell"] = static_cast<double>(cells.MemoryBytes()) / static_cast<double>(cells.size());
}
BENCHMARK(BM_PredictMillionCells)->Unit(benchmark::kMillisecond);

// A static place (the same room scan every 10 minutes for a day): every
// cell costs its 2-byte gain beyond the OctoMap node.
void BM_StaticCellBytes(benchmark::State& state) {
  OctreeOptions o;
  o.resolution_m = 0.1;
  o.max_range_m = 6.0;
  const Cloud cloud = RoomCloud();
  MemoryReport m;
  for (auto _ : state) {
    PlaceMapBuilder b({"static", {}}, o);
    Ticks t = ParseIsoUtc("2026-11-02T00:00");
    for (int i = 0; i < 144; ++i, t += 600 * kTicksPerSecond) b.Insert(t, Eigen::Vector3f(0, 0, 1), cloud);
    const PlaceMap map = b.Finish();
    m = Measure(map);
    benchmark::DoNotOptimize(m.cells);
  }
  state.counters["cells"] = static_cast<double>(m.cells);
  state.counters["dynamic"] = static_cast<double>(m.dynamic_cells);
  state.counters["spectral_B_per_cell"] = m.spectral_bytes_per_cell;
  state.counters["octree_B_per_cell"] = m.node_bytes_per_cell;
  state.counters["compression"] = m.compression_ratio;
}
BENCHMARK(BM_StaticCellBytes)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
