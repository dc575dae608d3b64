#include "store_fixtures.h"

#include <array>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

namespace evermap::testing {
namespace {

using map::AdaptiveView;
using map::HybridMap;
using map::MapNode;
using map::NodeId;

vision::ViewKeypoint RandomKeypoint(const vision::EquirectCamera& camera, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, camera.width() - 1.0);
  std::uniform_real_distribution<double> v(0.0, camera.height() - 1.0);
  std::uniform_real_distribution<float> response(1e-4f, 1e-2f);
  std::uniform_int_distribution<int> octave(0, 3);
  vision::ViewKeypoint k;
  k.pixel = {u(rng), v(rng)};
  k.response = response(rng);
  k.octave = octave(rng);
  k.size_px = 31.0f * std::pow(1.2f, static_cast<float>(k.octave));
  return k;
}

void AppendRandomDescriptor(vision::DescriptorMatrix& d, std::mt19937_64& rng) {
  std::array<uint8_t, 32> row;
  for (size_t i = 0; i < row.size(); i += 8) {
    const uint64_t bits = rng();
    for (size_t b = 0; b < 8; ++b) row[i + b] = static_cast<uint8_t>(bits >> (8 * b));
  }
  d.AppendBinary(row);
}

vision::SphericalView RandomView(int n, std::mt19937_64& rng) {
  const auto camera = vision::EquirectCamera::SquarePixels(1024, 320);
  std::vector<vision::ViewKeypoint> keypoints;
  vision::DescriptorMatrix descriptors(vision::DescriptorKind::kBinary, 32);
  descriptors.Reserve(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    keypoints.push_back(RandomKeypoint(camera, rng));
    AppendRandomDescriptor(descriptors, rng);
  }
  return vision::SphericalView(camera, vision::DetectorKind::kOrbUpright, std::move(keypoints),
                               std::move(descriptors));
}

// A day's view: ~70 % of the stored features re-detected (same keypoint and
// descriptor), plus ~20 % new ones.
void ApplyRandomDay(MapNode& node, int64_t day, std::mt19937_64& rng) {
  const vision::SphericalView& stored = node.adaptive.features();
  const auto& ids = node.adaptive.ids();
  std::bernoulli_distribution keep(0.7);
  std::vector<vision::ViewKeypoint> keypoints;
  vision::DescriptorMatrix descriptors(vision::DescriptorKind::kBinary, 32);
  std::vector<std::optional<memory::FeatureId>> matched;
  for (size_t i = 0; i < stored.size(); ++i) {
    if (!keep(rng)) continue;
    keypoints.push_back(stored.keypoints()[i]);
    descriptors.AppendBinary(stored.descriptors().BinaryRow(i));
    matched.push_back(ids[i]);
  }
  const int fresh = static_cast<int>(stored.size() / 5) + 1;
  for (int i = 0; i < fresh; ++i) {
    keypoints.push_back(RandomKeypoint(stored.camera(), rng));
    AppendRandomDescriptor(descriptors, rng);
    matched.push_back(std::nullopt);
  }
  const uint32_t matches = static_cast<uint32_t>(matched.size()) - static_cast<uint32_t>(fresh);
  const vision::SphericalView view(stored.camera(), stored.detector(), std::move(keypoints),
                                   std::move(descriptors));
  const memory::UpdateReport report = node.adaptive.ApplyDay(view, matched);
  map::DayRecord record;
  record.day = day;
  record.view_time = node.created + day * 864'000'000'000LL;
  record.static_matches = matches / 2;
  record.adaptive_matches = matches;
  record.yaw_rad = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
  record.added = static_cast<uint32_t>(report.added);
  record.promoted = static_cast<uint32_t>(report.promoted);
  record.forgotten = static_cast<uint32_t>(report.forgotten());
  record.ltm_size = static_cast<uint32_t>(node.adaptive.memory().Count(memory::Store::kLongTerm));
  record.stm_size = static_cast<uint32_t>(node.adaptive.memory().Count(memory::Store::kShortTerm));
  node.days.push_back(record);
}

}  // namespace

map::HybridMap MakeSyntheticMap(const SyntheticMapSpec& spec) {
  std::mt19937_64 rng(spec.seed);
  HybridMap m;
  m.memory_options = {3, 7};
  m.teach_source = "synthetic seed " + std::to_string(spec.seed);
  m.created = 134'000'000'000'000'000LL + static_cast<int64_t>(spec.seed);
  std::normal_distribution<double> noise(0.0, 0.02);
  for (int i = 0; i < spec.nodes; ++i) {
    const NodeId id = static_cast<NodeId>(10 + 2 * i);  // sparse ids on purpose
    MapNode node;
    node.id = id;
    node.created = m.created + i * 50'000'000LL;
    node.static_view = RandomView(spec.features_per_node, rng);
    node.adaptive = AdaptiveView::FromTeachView(node.static_view, m.memory_options);
    for (int d = 0; d < spec.days; ++d) ApplyRandomDay(node, 20000 + d, rng);
    m.nodes.emplace(id, std::move(node));
    // A path that winds around: 2 m steps, turning slowly.
    const double a = 0.3 * i;
    m.graph.poses[id] = {4.0 * std::cos(a) + noise(rng), 4.0 * std::sin(a) + noise(rng),
                         std::remainder(a + M_PI / 2, 2 * M_PI)};
  }
  m.graph.root = 10;
  NodeId previous = 0;
  bool first = true;
  for (const auto& [id, pose] : m.graph.poses) {
    if (!first) {
      map::GraphEdge e;
      e.from = previous;
      e.to = id;
      e.kind = map::EdgeKind::kOdometry;
      e.measurement = evermap::Between(m.graph.poses.at(previous), pose);
      e.information = Eigen::Vector3d(400.0, 400.0, 2500.0).asDiagonal();
      e.information(0, 1) = e.information(1, 0) = 12.5;
      m.graph.edges.push_back(e);
    }
    previous = id;
    first = false;
  }
  // Visual edges between nodes two apart.
  for (int i = 0; i + 2 < spec.nodes; i += 2) {
    map::GraphEdge e;
    e.from = static_cast<NodeId>(10 + 2 * i);
    e.to = static_cast<NodeId>(10 + 2 * (i + 2));
    e.kind = map::EdgeKind::kVisual;
    e.measurement = evermap::Between(m.graph.poses.at(e.from), m.graph.poses.at(e.to));
    e.information = Eigen::Vector3d(100.0, 100.0, 900.0).asDiagonal();
    m.graph.edges.push_back(e);
  }
  for (int d = 0; d < spec.days; ++d) m.applied_days.push_back(20000 + d);
  return m;
}

}  // namespace evermap::testing
