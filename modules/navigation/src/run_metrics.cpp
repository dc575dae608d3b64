#include "evermap/navigation/run_metrics.h"

#include <algorithm>

namespace evermap::navigation {

std::vector<NodeScore> ScoreNodes(const Route& route, std::span<const GuideSample> samples, size_t nodes_reached) {
  std::vector<NodeScore> scores(route.nodes.size());
  std::vector<double> sums(route.nodes.size(), 0.0);
  for (size_t i = 0; i < route.nodes.size(); ++i) {
    scores[i].node = route.nodes[i];
    scores[i].reached = i < nodes_reached;
  }
  auto add = [&](size_t position, const std::optional<NodeMeasurement>& m) {
    if (!m || position >= scores.size()) return;
    NodeScore& s = scores[position];
    s.best_similarity = std::max(s.best_similarity, m->similarity);
    sums[position] += m->similarity;
    ++s.panoramas;
  };
  for (const GuideSample& sample : samples) {
    if (!sample.current) continue;
    add(sample.leg, sample.current);
    add(sample.leg + 1, sample.next);
  }
  for (size_t i = 0; i < scores.size(); ++i) {
    if (scores[i].panoramas > 0) scores[i].mean_similarity = sums[i] / scores[i].panoramas;
  }
  return scores;
}

RunMetrics ComputeRunMetrics(std::span<const Point2> driven, std::span<const Point2> reference, const Route& route,
                             std::span<const GuideSample> samples, size_t nodes_reached,
                             const MetricOptions& options) {
  RunMetrics m;
  m.length_m = TrajectoryLength(driven);
  m.bending_energy = BendingEnergy(driven, options);
  if (!driven.empty()) {
    const LateralDeviation lateral = LateralDeviationFrom(driven, reference, options);
    m.lateral_mean_m = lateral.mean_m;
    m.lateral_max_m = lateral.max_m;
  }
  m.nodes_reached = nodes_reached;
  m.nodes = ScoreNodes(route, samples, nodes_reached);
  double sum = 0.0;
  int n = 0;
  for (const GuideSample& s : samples) {
    if (!s.current) continue;
    sum += s.current->similarity;
    ++n;
  }
  if (n > 0) m.path_similarity_mean = sum / n;
  return m;
}

}  // namespace evermap::navigation
