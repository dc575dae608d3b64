// The map pipelines on simulator data: teach on the shipped teach run, then
// ten route days (six in the short variant) with the office's daily changes (recorded here through the
// simulator), localisation accuracy against ground truth and the paper's
// effect (Dayoub et al. §4): the adaptive view becomes more similar to the
// day's views than the static teach view.
//
// Every test reads one fixture built once for the suite (SetUpTestSuite):
// the ten recorded days are the expensive part, so tests/map/CMakeLists.txt
// runs this whole program as one ctest entry.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <vector>

#include "evermap/core/time.h"
#include "evermap/map/daily_update.h"
#include "evermap/map/localiser.h"
#include "evermap/map/teach.h"
#include "sim_keyframes.h"
#include "test_files.h"

namespace evermap::map {
namespace {

using testing::SimRun;

// Ten route days; six in the short variant (EVERMAP_TEST_SCALE=short), the
// fewest that still hold two days after the first adapted one (n = 3 STM
// stages: the fifth update is the first where the views may differ).
const int kRouteDays = evermap::testing::ShortTestScale() ? 6 : 10;

struct Fixture {
  PipelineOptions options;
  SimRun teach;
  TeachResult taught;
  SimRun route;
  HybridMap updated;                  // after every route day
  std::vector<UpdateResult> updates;  // one per day, in order
  std::vector<HybridMap> before_day;  // the map each day was localised against
  int64_t teach_day = 0;
};

Fixture* g = nullptr;

class PipelineSim : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    g = new Fixture;
    g->teach = testing::ReadSimRawlog(
        (evermap::testing::SourceDir() / "rawlogs" / "teach.rawlog").string());
    g->taught = Teach(g->teach.keyframes, g->options);
    g->teach_day = DayNumber(g->teach.keyframes.front().stamp, g->options.update.day_boundary_h);
    g->route = testing::RecordRouteDays(ParseIsoUtc("2026-11-03T10:00"), kRouteDays);
    // One update per day, as a robot would run them (one rawlog a night).
    g->updated = g->taught.map;
    std::map<int64_t, std::vector<Keyframe>> days;
    for (const Keyframe& k : g->route.keyframes) {
      days[DayNumber(k.stamp, g->options.update.day_boundary_h)].push_back(k);
    }
    for (const auto& [day, keyframes] : days) {
      g->before_day.push_back(g->updated);
      g->updates.push_back(ApplyDailyUpdate(g->updated, keyframes, g->options));
    }
  }
  static void TearDownTestSuite() {
    delete g;
    g = nullptr;
  }
};

// Ground-truth position of node n (its teach keyframe).
const Pose2D& NodeTruth(NodeId n) { return g->teach.truth[g->taught.report.node_keyframes[n]]; }

TEST_F(PipelineSim, TeachPlacesTenNodesAtTheConfiguredSpacing) {
  const TeachReport& r = g->taught.report;
  std::printf(
      "teach: %zu keyframes, %.2f m travelled, %zu nodes, %zu odometry + %zu visual edges, %zu "
      "revisits\n",
      r.keyframes, r.travelled_m, r.node_keyframes.size(), r.odometry_edges, r.visual_edges,
      r.loop_revisits);
  ASSERT_EQ(g->taught.map.nodes.size(), 10u);
  EXPECT_FALSE(g->taught.map.Validate().has_value());
  for (NodeId n = 1; n < 10; ++n) {
    const double d = Distance(NodeTruth(n - 1), NodeTruth(n));
    EXPECT_NEAR(d, g->options.teach.node_spacing_m, 0.4) << "nodes " << n - 1 << " and " << n;
  }
  EXPECT_EQ(r.odometry_edges, 9u);
}

TEST_F(PipelineSim, TeachClosesTheLoopWithAVisualEdge) {
  // The last node is near the first and they share a visual edge.
  ASSERT_EQ(g->taught.map.nodes.size(), 10u);
  EXPECT_LT(Distance(NodeTruth(9), NodeTruth(0)), 2.0 * g->options.teach.node_spacing_m);
  bool loop_edge = false;
  for (const GraphEdge& e : g->taught.map.graph.edges) {
    if (e.kind == EdgeKind::kVisual && e.from == 0 && e.to == 9) loop_edge = true;
  }
  EXPECT_TRUE(loop_edge);
}

// Mean position error of the nodes' poses in `poses` (relative to node 0)
// against ground truth, node 0's true pose being the map frame.
double MeanNodeError(const std::vector<Pose2D>& poses, const std::vector<size_t>& node_keyframes,
                     const SimRun& run) {
  double sum = 0;
  for (size_t n = 0; n < poses.size(); ++n) {
    sum += Distance(Compose(run.truth[node_keyframes[0]], poses[n]), run.truth[node_keyframes[n]]);
  }
  return sum / static_cast<double>(poses.size());
}

// The nodes' odometry poses relative to node 0 (what the graph starts from).
std::vector<Pose2D> OdometryNodePoses(const std::vector<Keyframe>& keyframes,
                                      const std::vector<size_t>& node_keyframes) {
  std::vector<Pose2D> out;
  const Pose2D& odo0 = keyframes[node_keyframes[0]].odometry;
  for (size_t k : node_keyframes) out.push_back(Between(odo0, keyframes[k].odometry));
  return out;
}

std::vector<Pose2D> GraphNodePoses(const TeachResult& t) {
  std::vector<Pose2D> out;
  for (NodeId n = 0; n < t.report.node_keyframes.size(); ++n) out.push_back(t.map.graph.poses.at(n));
  return out;
}

// The run's keyframes with a systematic odometry error added, as from a
// miscalibrated wheel: every increment between consecutive keyframes turns
// by an extra `yaw_per_m_rad` per metre driven and is `scale` times longer.
std::vector<Keyframe> WithOdometryDrift(const std::vector<Keyframe>& keyframes, double yaw_per_m_rad,
                                        double scale) {
  std::vector<Keyframe> out = keyframes;
  for (size_t i = 1; i < out.size(); ++i) {
    const Pose2D step = Between(keyframes[i - 1].odometry, keyframes[i].odometry);
    const double length = std::hypot(step.x, step.y);
    out[i].odometry = Compose(out[i - 1].odometry,
                              Pose2D{scale * step.x, scale * step.y, step.yaw + yaw_per_m_rad * length});
  }
  return out;
}

// Teach without the optimiser: its graph must hold exactly the odometry, so
// the error checks below compare the optimiser against a no-op.
double UnoptimisedNodeError(const SimRun& run) {
  PipelineOptions o = g->options;
  o.teach.optimise = false;
  const TeachResult raw = Teach(run.keyframes, o);
  return MeanNodeError(GraphNodePoses(raw), raw.report.node_keyframes, run);
}

// The simulator's odometry is already good on the teach run (measured: mean
// node error 0.111 m from odometry, 0.105 m optimised): the optimiser must
// still gain at least half of the measured 6 mm.
TEST_F(PipelineSim, OptimiserImprovesOnOdometry) {
  const TeachReport& r = g->taught.report;
  ASSERT_EQ(g->taught.map.nodes.size(), 10u);
  EXPECT_TRUE(r.optimised) << r.optimiser_summary;
  const double odo_error =
      MeanNodeError(OdometryNodePoses(g->teach.keyframes, r.node_keyframes), r.node_keyframes, g->teach);
  const double map_error = MeanNodeError(GraphNodePoses(g->taught), r.node_keyframes, g->teach);
  std::printf("teach: mean node position error odometry %.3f m, optimised %.3f m (%s)\n", odo_error,
              map_error, r.optimiser_summary.c_str());
  EXPECT_NEAR(UnoptimisedNodeError(g->teach), odo_error, 1e-9);
  EXPECT_LE(map_error, odo_error - 0.003);
}

// The teach run with a miscalibrated wheel added (2 deg of extra turn per
// metre, 3 % too long): the visual edges and the loop closure must pull the
// nodes back. Measured: 10 nodes, 10 visual edges, mean node error 0.838 m
// from odometry, 0.180 m optimised (ratio 0.21); required: ratio <= 0.35.
TEST_F(PipelineSim, OptimiserCorrectsInjectedOdometryDrift) {
  SimRun drifted = g->teach;
  drifted.keyframes = WithOdometryDrift(g->teach.keyframes, 2.0 * std::numbers::pi / 180.0, 1.03);
  const TeachResult t = Teach(drifted.keyframes, g->options);
  ASSERT_TRUE(t.report.optimised) << t.report.optimiser_summary;
  ASSERT_GE(t.map.nodes.size(), 9u);
  const double odo_error = MeanNodeError(OdometryNodePoses(drifted.keyframes, t.report.node_keyframes),
                                         t.report.node_keyframes, drifted);
  const double map_error = MeanNodeError(GraphNodePoses(t), t.report.node_keyframes, drifted);
  std::printf("drifted teach: %zu nodes, %zu visual edges, mean node position error odometry %.3f m, "
              "optimised %.3f m\n",
              t.map.nodes.size(), t.report.visual_edges, odo_error, map_error);
  EXPECT_GT(odo_error, 0.5) << "the injected drift no longer shows in the odometry";
  EXPECT_NEAR(UnoptimisedNodeError(drifted), odo_error, 1e-9);
  EXPECT_LE(map_error, 0.35 * odo_error);
}

TEST_F(PipelineSim, SimilarityDropPlacesNodesEarly) {
  // A threshold no pair of views reaches: a node as soon as min_node_gap_m
  // has been travelled since the last one.
  PipelineOptions o = g->options;
  o.teach.similarity_drop_min = 100000;
  o.teach.min_node_gap_m = 0.5;
  o.teach.visual_edge_radius_m = 1.5;
  const TeachResult r = Teach(g->teach.keyframes, o);
  EXPECT_GT(r.report.similarity_nodes, 20u);
  const auto& nodes = r.report.node_keyframes;
  double travelled = 0;
  std::vector<double> at(g->teach.keyframes.size(), 0.0);
  for (size_t i = 1; i < at.size(); ++i) {
    travelled += Distance(g->teach.keyframes[i - 1].odometry, g->teach.keyframes[i].odometry);
    at[i] = travelled;
  }
  for (size_t n = 1; n < nodes.size(); ++n) {
    EXPECT_GE(at[nodes[n]] - at[nodes[n - 1]], 0.5 - 1e-9) << n;
    EXPECT_LT(at[nodes[n]] - at[nodes[n - 1]], 1.0) << n;
  }
}

// Panoramas within 0.5 m of a node's true position and the node they must
// localise to.
struct NearQuery {
  size_t keyframe;
  size_t day;  // index into g->updates
  NodeId node;
};

std::vector<NearQuery> NearQueries() {
  std::vector<NearQuery> out;
  size_t day = 0;
  int64_t current = DayNumber(g->route.keyframes.front().stamp, g->options.update.day_boundary_h);
  for (size_t i = 0; i < g->route.keyframes.size(); ++i) {
    const int64_t d = DayNumber(g->route.keyframes[i].stamp, g->options.update.day_boundary_h);
    if (d != current) {
      ++day;
      current = d;
    }
    for (const auto& [id, node] : g->taught.map.nodes) {
      const Pose2D& t = g->teach.truth[g->taught.report.node_keyframes[id]];
      if (Distance(t, g->route.truth[i]) <= 0.5) out.push_back({i, day, id});
    }
  }
  return out;
}

void ExpectLocalises(ViewMode mode) {
  const std::vector<NearQuery> queries = NearQueries();
  ASSERT_GE(queries.size(), 10u * kRouteDays);
  size_t right = 0;
  std::vector<std::unique_ptr<Localiser>> localisers;
  for (const HybridMap& m : g->before_day) {
    localisers.push_back(std::make_unique<Localiser>(m, mode, g->options.localise,
                                                     g->options.matching, g->options.pose));
  }
  for (const NearQuery& q : queries) {
    const LocaliseResult r = localisers[q.day]->Localise(g->route.keyframes[q.keyframe].view);
    if (r.best && *r.best == q.node) ++right;
  }
  const double rate = static_cast<double>(right) / static_cast<double>(queries.size());
  std::printf(
      "localisation (%s): %zu / %zu panoramas within 0.5 m of a node on the right node (%.1f %%)\n",
      std::string(ViewModeName(mode)).c_str(), right, queries.size(), 100.0 * rate);
  EXPECT_GE(rate, 0.95);
}

TEST_F(PipelineSim, LocalisesPanoramasNearNodesStatic) { ExpectLocalises(ViewMode::kStatic); }
TEST_F(PipelineSim, LocalisesPanoramasNearNodesAdaptive) { ExpectLocalises(ViewMode::kAdaptive); }

double Mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}
double Std(const std::vector<double>& v) {
  const double m = Mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return v.size() < 2 ? 0.0 : std::sqrt(s / static_cast<double>(v.size() - 1));
}

// The paper's effect. With n STM stages a feature first seen on the first
// route day reaches LTM on the (n+1)-th update, so the reference view can
// first differ from the static one on the update after that: with the
// default n = 3 that is the route's fifth day (calendar day 6, the teach day
// being day 1). From then on the adaptive view must beat the static one on
// at least 80 % of the updated nodes of every day.
TEST_F(PipelineSim, AdaptiveViewBecomesMoreSimilarThanTheStaticView) {
  const int first_better_update = g->options.memory.stm_stages + 1;  // 0-based index of the update
  std::vector<double> all_static, all_adaptive;
  for (size_t u = 0; u < g->updates.size(); ++u) {
    ASSERT_EQ(g->updates[u].days.size(), 1u);
    const DayUpdate& d = g->updates[u].days.front();
    EXPECT_FALSE(d.skipped);
    std::vector<double> st, ad;
    size_t better = 0;
    for (const NodeUpdate& n : d.nodes) {
      st.push_back(n.record.static_matches);
      ad.push_back(n.record.adaptive_matches);
      if (n.record.adaptive_matches > n.record.static_matches) ++better;
    }
    std::printf(
        "day %2lld: %zu views, %zu nodes updated, similarity static %.1f +- %.1f, adaptive %.1f +- "
        "%.1f, "
        "adaptive better on %zu\n",
        static_cast<long long>(d.day - g->teach_day + 1), static_cast<size_t>(d.views),
        d.nodes.size(), Mean(st), Std(st), Mean(ad), Std(ad), better);
    EXPECT_GE(d.nodes.size(), 9u) << "day " << d.day;
    if (static_cast<int>(u) >= first_better_update) {
      EXPECT_GE(static_cast<double>(better), 0.8 * static_cast<double>(d.nodes.size()))
          << "day " << d.day;
      all_static.insert(all_static.end(), st.begin(), st.end());
      all_adaptive.insert(all_adaptive.end(), ad.begin(), ad.end());
    }
  }
  std::printf("from the first adapted day on: static %.1f +- %.1f, adaptive %.1f +- %.1f matches\n",
              Mean(all_static), Std(all_static), Mean(all_adaptive), Std(all_adaptive));
  EXPECT_GT(Mean(all_adaptive), Mean(all_static));
}

TEST_F(PipelineSim, MemoryStaysBoundedAndConsistent) {
  for (const auto& [id, node] : g->updated.nodes) {
    EXPECT_EQ(node.days.size(), static_cast<size_t>(kRouteDays)) << "node " << id;
    const size_t ltm = node.adaptive.memory().Count(memory::Store::kLongTerm);
    const size_t stm = node.adaptive.memory().Count(memory::Store::kShortTerm);
    EXPECT_EQ(node.adaptive.features().size(), ltm + stm);
    // At most what the last r + n views brought in (memory.h).
    const size_t bound =
        static_cast<size_t>(g->options.memory.ltm_stages + g->options.memory.stm_stages + 1) *
        static_cast<size_t>(testing::SimFeatures().max_features);
    EXPECT_LE(ltm + stm, bound);
    ASSERT_FALSE(node.days.empty());
    EXPECT_EQ(node.days.back().ltm_size, ltm);
    EXPECT_EQ(node.days.back().stm_size, stm);
  }
  EXPECT_FALSE(g->updated.Validate().has_value());
  EXPECT_EQ(g->updated.applied_days.size(), static_cast<size_t>(kRouteDays));
}

TEST_F(PipelineSim, ReapplyingADayIsANoOp) {
  HybridMap again = g->updated;
  const UpdateResult r = ApplyDailyUpdate(again, g->route.keyframes, g->options);
  ASSERT_EQ(r.days.size(), static_cast<size_t>(kRouteDays));
  for (const DayUpdate& d : r.days) {
    EXPECT_TRUE(d.skipped);
    EXPECT_TRUE(d.nodes.empty());
  }
  EXPECT_TRUE(again == g->updated);
}

TEST_F(PipelineSim, UpdateIsDeterministic) {
  HybridMap a = g->before_day.back();
  HybridMap b = g->before_day.back();
  std::vector<Keyframe> last;
  const int64_t day = g->updates.back().days.front().day;
  for (const Keyframe& k : g->route.keyframes) {
    if (DayNumber(k.stamp, g->options.update.day_boundary_h) == day) last.push_back(k);
  }
  ApplyDailyUpdate(a, last, g->options);
  ApplyDailyUpdate(b, last, g->options);
  EXPECT_TRUE(a == b);
  EXPECT_TRUE(a == g->updated);
}

// views_per_node = 3: the node's three best views of the day all give
// detections, the best alone new features. Against the paper's single view
// on the same day and map: at least as many stored features detected per
// node (more over the map), the same chosen view and the same new features,
// and fewer LTM features missed.
TEST_F(PipelineSim, MoreViewsPerNodeDetectMoreStoredFeatures) {
  std::vector<Keyframe> last;
  const int64_t day = g->updates.back().days.front().day;
  for (const Keyframe& k : g->route.keyframes) {
    if (DayNumber(k.stamp, g->options.update.day_boundary_h) == day) last.push_back(k);
  }
  PipelineOptions single = g->options;
  single.update.views_per_node = 1;
  PipelineOptions three = g->options;
  three.update.views_per_node = 3;
  HybridMap one_map = g->before_day.back();
  HybridMap three_map = g->before_day.back();
  const UpdateResult one = ApplyDailyUpdate(one_map, last, single);
  const UpdateResult more = ApplyDailyUpdate(three_map, last, three);
  ASSERT_EQ(one.days.size(), 1u);
  ASSERT_EQ(more.days.size(), 1u);
  const std::vector<NodeUpdate>& a = one.days.front().nodes;
  const std::vector<NodeUpdate>& b = more.days.front().nodes;
  ASSERT_EQ(a.size(), b.size());
  uint32_t detected_one = 0, detected_three = 0, used_more = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].node, b[i].node);
    EXPECT_EQ(a[i].keyframe, b[i].keyframe) << "node " << a[i].node;
    EXPECT_EQ(a[i].views_used, 1u);
    EXPECT_EQ(b[i].views_used, std::min<uint32_t>(3u, b[i].candidates));
    EXPECT_GE(b[i].matched_stored, a[i].matched_stored) << "node " << a[i].node;
    EXPECT_EQ(b[i].record.added, a[i].record.added) << "node " << a[i].node;
    detected_one += a[i].matched_stored;
    detected_three += b[i].matched_stored;
    if (b[i].views_used > 1) ++used_more;
  }
  std::printf("stored features detected: %u with one view per node, %u with three\n", detected_one,
              detected_three);
  EXPECT_GE(used_more, a.size() / 2);
  EXPECT_GT(detected_three, detected_one);
  size_t ltm_one = 0, ltm_three = 0;
  for (const auto& [id, node] : one_map.nodes) ltm_one += node.adaptive.memory().Count(memory::Store::kLongTerm);
  for (const auto& [id, node] : three_map.nodes) {
    ltm_three += node.adaptive.memory().Count(memory::Store::kLongTerm);
  }
  EXPECT_GE(ltm_three, ltm_one);
}

}  // namespace
}  // namespace evermap::map
