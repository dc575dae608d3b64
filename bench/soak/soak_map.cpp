#include "soak_map.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <random>

#include "evermap/core/ini.h"
#include "evermap/core/time.h"
#include "evermap/map/daily_update.h"
#include "evermap/map/map_bundle.h"
#include "evermap/map/map_options.h"
#include "soak_calendar.h"
#include "soak_office.h"

namespace evermap::soak {
namespace {

constexpr int64_t kDayTicks = 86'400LL * kTicksPerSecond;

// The taught map: node i at (2 i, 0), facing +x, its teach view taken at
// the node on day 0; odometry edges along the line (as `map build` makes).
map::HybridMap TeachMap(const std::vector<OfficeNode>& offices, const map::PipelineOptions& o,
                        Ticks t0, std::mt19937_64& rng) {
  map::HybridMap m;
  m.memory_options = o.memory;
  m.teach_source = "soak: synthetic office";
  m.created = t0;
  for (size_t i = 0; i < offices.size(); ++i) {
    map::MapNode node;
    node.id = static_cast<map::NodeId>(i);
    node.created = t0 + static_cast<Ticks>(i) * 60 * kTicksPerSecond;
    node.static_view = offices[i].View(offices[i].pose(), rng);
    node.adaptive = map::AdaptiveView::FromTeachView(node.static_view, o.memory);
    m.graph.poses[node.id] = offices[i].pose();
    m.nodes.emplace(node.id, std::move(node));
    if (i > 0) {
      map::GraphEdge e;
      e.from = static_cast<map::NodeId>(i - 1);
      e.to = static_cast<map::NodeId>(i);
      e.kind = map::EdgeKind::kOdometry;
      e.measurement = Between(offices[i - 1].pose(), offices[i].pose());
      e.information = Eigen::Vector3d(400.0, 400.0, 2500.0).asDiagonal();
      m.graph.edges.push_back(e);
    }
  }
  m.graph.root = 0;
  return m;
}

// The day's run: two panoramas per node (see soak_map.h).
std::vector<map::Keyframe> DayKeyframes(const std::vector<OfficeNode>& offices, Ticks day_start,
                                        std::mt19937_64& rng) {
  std::vector<map::Keyframe> out;
  std::normal_distribution<double> near(0.0, 0.05);
  std::uniform_real_distribution<double> yaw(-0.5, 0.5), dir(-M_PI, M_PI);
  for (size_t i = 0; i < offices.size(); ++i) {
    const Pose2D& p = offices[i].pose();
    const double a = dir(rng);
    const Pose2D poses[2] = {{p.x + near(rng), p.y + near(rng), yaw(rng)},
                             {p.x + 0.4 * std::cos(a), p.y + 0.4 * std::sin(a), yaw(rng)}};
    for (int v = 0; v < 2; ++v) {
      map::Keyframe k;
      k.stamp = day_start + (static_cast<Ticks>(i) * 120 + v * 30) * kTicksPerSecond;
      k.odometry = poses[v];
      k.view = offices[i].View(poses[v], rng);
      out.push_back(std::move(k));
    }
  }
  return out;
}

Row Measure(const map::HybridMap& m, const std::string& bundle, int day, int last_day, int every,
            double updated_share, uint64_t created) {
  Row r;
  r.part = "map";
  r.day = day;
  r.month = MonthOfRow(day, last_day, every);
  const ProcessMemory mem = ReadProcessMemory();
  r.values.emplace_back("rss_kib", static_cast<double>(mem.rss_kib));
  r.values.emplace_back("hwm_kib", static_cast<double>(mem.hwm_kib));
  r.values.emplace_back("bundle_bytes", static_cast<double>(DiskBytes(bundle)));
  {
    // The same map without its per-day history (MapNode::days and
    // HybridMap::applied_days), saved beside it: what the memory itself costs.
    map::HybridMap stripped = m;
    stripped.applied_days.clear();
    for (auto& [id, node] : stripped.nodes) node.days.clear();
    const std::string scratch = bundle + "-no-history";
    map::SaveBundle(stripped, scratch);
    r.values.emplace_back("bundle_no_history_bytes", static_cast<double>(DiskBytes(scratch)));
    r.values.emplace_back("history_bytes",
                          static_cast<double>(DiskBytes(bundle)) - static_cast<double>(DiskBytes(scratch)));
  }
  for (const char* f : {"nodes.evmn", "map.evmm", "graph.graph", "manifest.json"}) {
    std::string name = f;
    std::replace(name.begin(), name.end(), '.', '_');
    r.values.emplace_back(name + "_bytes", static_cast<double>(DiskBytes(bundle + "/" + f)));
  }
  double ltm = 0, stm = 0, records = 0, features = 0;
  double ltm_min = 1e18, ltm_max = 0, stm_min = 1e18, stm_max = 0, next_id = 0;
  for (const auto& [id, node] : m.nodes) {
    const double l = static_cast<double>(node.adaptive.memory().Count(memory::Store::kLongTerm));
    const double s = static_cast<double>(node.adaptive.memory().Count(memory::Store::kShortTerm));
    ltm += l;
    stm += s;
    ltm_min = std::min(ltm_min, l);
    ltm_max = std::max(ltm_max, l);
    stm_min = std::min(stm_min, s);
    stm_max = std::max(stm_max, s);
    records += static_cast<double>(node.days.size());
    features += static_cast<double>(node.adaptive.features().size());
    next_id = std::max(next_id, static_cast<double>(node.adaptive.next_id()));
  }
  for (const auto& [id, node] : m.nodes) {
    r.values.emplace_back("ltm_node" + std::to_string(id),
                          static_cast<double>(node.adaptive.memory().Count(memory::Store::kLongTerm)));
    r.values.emplace_back("stm_node" + std::to_string(id),
                          static_cast<double>(node.adaptive.memory().Count(memory::Store::kShortTerm)));
  }
  r.values.emplace_back("ltm_total", ltm);
  r.values.emplace_back("stm_total", stm);
  r.values.emplace_back("ltm_min", ltm_min);
  r.values.emplace_back("ltm_max", ltm_max);
  r.values.emplace_back("stm_min", stm_min);
  r.values.emplace_back("stm_max", stm_max);
  r.values.emplace_back("stored_features", features);
  r.values.emplace_back("max_next_id", next_id);
  r.values.emplace_back("day_records", records);
  r.values.emplace_back("applied_days", static_cast<double>(m.applied_days.size()));
  r.values.emplace_back("office_features_created", static_cast<double>(created));
  r.values.emplace_back("nodes_updated_share", updated_share);
  return r;
}

}  // namespace

void RunMapSoak(const MapSoakOptions& options, const std::function<void(const Row&)>& emit) {
  const map::PipelineOptions pipeline = map::PipelineOptionsFromIni(config::IniFile::Load(options.map_ini));
  std::mt19937_64 rng(options.seed);
  std::vector<OfficeNode> offices;
  for (int i = 0; i < options.nodes; ++i) offices.emplace_back(Pose2D{2.0 * i, 0.0, 0.0}, rng);
  const Ticks t0 = ParseIsoUtc("2027-01-01T10:00");
  const std::string bundle = (std::filesystem::path(options.dir) / "soak.evmap").string();
  std::filesystem::remove_all(bundle);
  std::filesystem::remove_all(bundle + "-no-history");
  map::SaveBundle(TeachMap(offices, pipeline, t0, rng), bundle);

  map::HybridMap current;
  uint64_t updated = 0, possible = 0;
  for (int day = 1; day <= options.days; ++day) {
    for (OfficeNode& o : offices) o.Step(day, rng);
    const std::vector<map::Keyframe> keyframes = DayKeyframes(offices, t0 + day * kDayTicks, rng);
    {
      // What `evermap map update` does with one day's rawlog.
      const FileLock lock = map::LockBundle(bundle);
      current = map::LoadBundle(bundle);
      const map::UpdateResult result = map::ApplyDailyUpdate(current, keyframes, pipeline);
      for (const map::DayUpdate& d : result.days) updated += d.nodes.size();
      possible += offices.size();
      map::SaveBundle(current, bundle);
    }
    if (MonthOfRow(day, options.days, options.every) != 0) {
      uint64_t created = 0;
      for (const OfficeNode& o : offices) created += o.features_created();
      emit(Measure(current, bundle, day, options.days, options.every,
                   static_cast<double>(updated) / static_cast<double>(possible), created));
      updated = possible = 0;
    }
  }
}

}  // namespace evermap::soak
