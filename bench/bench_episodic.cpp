// The full default episodic experiment (issue 15: "a benchmark-style
// program, not a ctest"): 38 runs per robot over 8 weeks in the shipped
// office, once, with the acceptance figures as counters:
//   wall_s (target <= 300), best_view_ratio (>= 1.5), path_ratio (>= 1),
//   length_cv_static / _adaptive (<= 0.04), length_flat_* (1 = no trend),
//   reached_static / _adaptive (38 each), collisions (0).
// Run on demand: build/bench/bench_episodic (about 5 minutes).
#include <benchmark/benchmark.h>

#include <string>

#include "evermap/eval/episodic_experiment.h"
#include "evermap/eval/episodic_summary.h"
#include "evermap/sim/world.h"

namespace {

using namespace evermap;

void BM_EpisodicExperiment(benchmark::State& state) {
  const sim::World world = sim::World::Load(std::string(EVERMAP_SOURCE_DIR) + "/ini/worlds/office.ini");
  eval::EpisodicOptions options;
  options.schedule.start = ParseIsoUtc("2026-11-02T00:00");
  eval::EpisodicResult result;
  for (auto _ : state) {
    result = eval::RunEpisodicExperiment(world, sim::RigOptions{}, sim::RecordOptions{}, map::PipelineOptions{},
                                         vision::FeatureOptions{}, navigation::NavigationConfig{}, options);
  }
  const eval::EpisodicSummary s =
      eval::Summarise(result, options.schedule.start + 7 * 86400 * kTicksPerSecond);
  int reached_static = 0, reached_adaptive = 0, collisions = 0;
  for (const eval::EpisodicRun& r : result.runs) {
    (r.robot == eval::Robot::kStatic ? reached_static : reached_adaptive) += r.run.reached_goal ? 1 : 0;
    collisions += r.run.metrics.collisions;
  }
  state.counters["wall_s"] = result.wall_s;
  state.counters["best_view_ratio"] = s.best_view_ratio;
  state.counters["path_ratio"] = s.path_ratio;
  state.counters["length_cv_static"] = s.static_robot.length_cv;
  state.counters["length_cv_adaptive"] = s.adaptive_robot.length_cv;
  state.counters["length_flat_static"] = s.static_robot.length_trend_flat ? 1 : 0;
  state.counters["length_flat_adaptive"] = s.adaptive_robot.length_trend_flat ? 1 : 0;
  state.counters["reached_static"] = reached_static;
  state.counters["reached_adaptive"] = reached_adaptive;
  state.counters["collisions"] = collisions;
}
BENCHMARK(BM_EpisodicExperiment)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
