// Map store: saving and loading a 1000-node map bundle (~500 ORB features of
// 32 bytes per node in the static view, about as many in the adaptive view,
// 3 daily updates each) - target <= 1 s each - and Ceres pose-graph
// optimisation of a 1000-node graph (10 noisy laps with loop closures).
#include <benchmark/benchmark.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "evermap/map/graph_optimiser.h"
#include "evermap/map/map_bundle.h"
#include "store_fixtures.h"

namespace {

using namespace evermap;

const map::HybridMap& BigMap() {
  static const map::HybridMap m =
      testing::MakeSyntheticMap({.nodes = 1000, .features_per_node = 500, .days = 3, .seed = 7});
  return m;
}

struct ScratchDir {
  ScratchDir() {
    char pattern[] = "/tmp/evermap-bench-XXXXXX";
    path = ::mkdtemp(pattern);
  }
  ~ScratchDir() { std::filesystem::remove_all(path); }
  std::filesystem::path path;
};

uint64_t BundleBytes(const std::filesystem::path& bundle) {
  uint64_t total = 0;
  for (const auto& e : std::filesystem::directory_iterator(bundle)) total += e.file_size();
  return total;
}

void BM_SaveBundle1000(benchmark::State& state) {
  const map::HybridMap& m = BigMap();
  ScratchDir dir;
  const std::string bundle = (dir.path / "big.evmap").string();
  map::SaveBundle(m, bundle);  // so every timed save replaces a bundle
  for (auto _ : state) map::SaveBundle(m, bundle);
  state.counters["MiB"] = static_cast<double>(BundleBytes(bundle)) / (1 << 20);
}
BENCHMARK(BM_SaveBundle1000)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_LoadBundle1000(benchmark::State& state) {
  const map::HybridMap& m = BigMap();
  ScratchDir dir;
  const std::string bundle = (dir.path / "big.evmap").string();
  map::SaveBundle(m, bundle);
  size_t nodes = 0;
  for (auto _ : state) {
    const map::HybridMap loaded = map::LoadBundle(bundle);
    nodes = loaded.nodes.size();
    benchmark::DoNotOptimize(nodes);
  }
  if (nodes != m.nodes.size()) state.SkipWithError("loaded map differs");
  state.counters["MiB"] = static_cast<double>(BundleBytes(bundle)) / (1 << 20);
}
BENCHMARK(BM_LoadBundle1000)->Unit(benchmark::kMillisecond)->Iterations(5);

// 10 laps of 100 nodes on a circle, odometry with noise, closures between
// the same places of consecutive laps.
map::PoseGraph NoisyLoops(int laps, int per_lap, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> xy(0.0, 0.02);
  std::normal_distribution<double> yaw(0.0, 0.005);
  map::PoseGraph g;
  std::vector<evermap::Pose2D> truth;
  const int n = laps * per_lap;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / per_lap;
    const double r = 15.0 + 0.2 * (i / per_lap);
    truth.push_back({r * std::cos(a), r * std::sin(a), std::remainder(a + M_PI / 2, 2 * M_PI)});
  }
  g.root = 0;
  g.poses[0] = truth[0];
  for (int i = 1; i < n; ++i) {
    map::GraphEdge e;
    e.from = static_cast<map::NodeId>(i - 1);
    e.to = static_cast<map::NodeId>(i);
    evermap::Pose2D z = evermap::Between(truth[i - 1], truth[i]);
    z.x += xy(rng);
    z.y += xy(rng);
    z.yaw += yaw(rng);
    e.measurement = z;
    e.information = Eigen::Vector3d(2500, 2500, 40000).asDiagonal();
    g.edges.push_back(e);
    g.poses[e.to] = evermap::Compose(g.poses[e.from], z);
  }
  for (int i = 0; i + per_lap < n; ++i) {
    map::GraphEdge e;
    e.from = static_cast<map::NodeId>(i);
    e.to = static_cast<map::NodeId>(i + per_lap);
    e.kind = map::EdgeKind::kVisual;
    e.measurement = evermap::Between(truth[i], truth[i + per_lap]);
    e.information = Eigen::Vector3d(400, 400, 400).asDiagonal();
    g.edges.push_back(e);
  }
  return g;
}

void BM_OptimisePoseGraph1000(benchmark::State& state) {
  const map::PoseGraph initial = NoisyLoops(10, 100, 3);
  map::GraphOptimiserSummary summary;
  for (auto _ : state) {
    state.PauseTiming();
    map::PoseGraph g = initial;
    state.ResumeTiming();
    summary = map::OptimisePoseGraph(g, map::GraphOptimiserOptions{});
    benchmark::DoNotOptimize(g.poses.size());
  }
  state.counters["iterations"] = summary.iterations;
  state.counters["edges"] = static_cast<double>(initial.edges.size());
  if (!summary.converged) state.SkipWithError(summary.termination.c_str());
}
BENCHMARK(BM_OptimisePoseGraph1000)->Unit(benchmark::kMillisecond);

}  // namespace
