// The map pipelines' hot paths on the shipped simulator rawlogs (feature
// extraction excluded: keyframes are prepared once):
//   BM_DailyUpdate10Nodes - one day's update (39 panoramas) of the 10-node
//                           map taught from rawlogs/teach.rawlog (target <= 1 s);
//   BM_Localise100Nodes   - one localisation query against a 100-node map
//                           (target <= 30 ms), static and adaptive views.
#include <benchmark/benchmark.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "evermap/io/rawlog_source.h"
#include "evermap/map/daily_update.h"
#include "evermap/map/keyframe_reader.h"
#include "evermap/map/localiser.h"
#include "evermap/map/teach.h"

namespace {

using namespace evermap;

std::vector<map::Keyframe> ReadKeyframes(const std::string& name) {
  io::RawlogSource source(std::string(EVERMAP_SOURCE_DIR) + "/rawlogs/" + name);
  map::KeyframeReadOptions options;
  options.camera = vision::EquirectCamera(1024, 320, -0.5235987755982988, 0.7853981633974483);
  return map::ReadKeyframes(source, options).keyframes;
}

struct Data {
  std::vector<map::Keyframe> teach = ReadKeyframes("teach.rawlog");
  std::vector<map::Keyframe> day2 = ReadKeyframes("route_day2.rawlog");
  std::vector<map::Keyframe> day29 = ReadKeyframes("route_day29.rawlog");
  map::PipelineOptions options;
  map::HybridMap taught = map::Teach(teach, options).map;
};

const Data& Shared() {
  static const Data data;
  return data;
}

void BM_DailyUpdate10Nodes(benchmark::State& state) {
  const Data& d = Shared();
  size_t updated = 0;
  for (auto _ : state) {
    state.PauseTiming();
    map::HybridMap m = d.taught;
    state.ResumeTiming();
    const map::UpdateResult r = map::ApplyDailyUpdate(m, d.day2, d.options);
    updated = r.days.front().nodes.size();
    benchmark::DoNotOptimize(m);
  }
  state.counters["nodes"] = static_cast<double>(d.taught.nodes.size());
  state.counters["updated"] = static_cast<double>(updated);
  state.counters["panoramas"] = static_cast<double>(d.day2.size());
}
BENCHMARK(BM_DailyUpdate10Nodes)->Unit(benchmark::kMillisecond);

// 100 nodes: every teach panorama and the first 32 of day 2, each a node.
map::HybridMap HundredNodes(const Data& d) {
  map::HybridMap m;
  std::vector<const map::Keyframe*> frames;
  for (const auto& k : d.teach) frames.push_back(&k);
  for (const auto& k : d.day2) frames.push_back(&k);
  frames.resize(100);
  for (map::NodeId id = 0; id < 100; ++id) {
    map::MapNode n;
    n.id = id;
    n.created = frames[id]->stamp;
    n.static_view = frames[id]->view;
    n.adaptive = map::AdaptiveView::FromTeachView(n.static_view, m.memory_options);
    m.nodes.emplace(id, std::move(n));
    m.graph.poses[id] = {};
  }
  return m;
}

void BM_Localise100Nodes(benchmark::State& state) {
  const Data& d = Shared();
  const map::HybridMap m = HundredNodes(d);
  const map::ViewMode mode =
      state.range(0) == 0 ? map::ViewMode::kStatic : map::ViewMode::kAdaptive;
  const map::Localiser localiser(m, mode, d.options.localise, d.options.matching, d.options.pose);
  size_t q = 0;
  uint64_t similarity = 0;
  for (auto _ : state) {
    const map::LocaliseResult r = localiser.Localise(d.day29[q++ % d.day29.size()].view);
    similarity += r.similarity;
    benchmark::DoNotOptimize(r);
  }
  state.SetLabel(std::string(map::ViewModeName(mode)));
  state.counters["nodes"] = static_cast<double>(m.nodes.size());
  state.counters["mean_similarity"] =
      static_cast<double>(similarity) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Localise100Nodes)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
