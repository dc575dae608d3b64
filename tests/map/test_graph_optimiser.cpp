// OptimisePoseGraph: a synthetic two-lap loop with known truth, noisy
// odometry and loop closures; an outlier closure against the robust loss;
// gauge, wrap-around and error handling; options from INI.
#include "evermap/map/graph_optimiser.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"

namespace evermap::map {
namespace {

struct LoopProblem {
  std::map<NodeId, Pose2D> truth;
  PoseGraph graph;  // initial poses = dead reckoning from the noisy odometry
};

// Three laps around a 16-node circle of radius 5 m (the yaw passes +-pi on
// every lap); odometry with noise (its yaw noise makes dead reckoning drift),
// loop closures between the same places of consecutive laps.
constexpr int kPerLap = 16;
constexpr int kLaps = 3;
constexpr int kNodes = kPerLap * kLaps;
constexpr int kEdges = (kNodes - 1) + kPerLap * (kLaps - 1);

LoopProblem MakeLoop(uint64_t seed) {
  LoopProblem p;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> xy(0.0, 0.03);
  std::normal_distribution<double> yaw(0.0, 0.02);
  std::normal_distribution<double> closure(0.0, 0.03);
  for (int i = 0; i < kNodes; ++i) {
    const double a = 2 * M_PI * i / kPerLap;
    // Each lap 0.3 m further out, so closures are not identities.
    const double r = 5.0 + 0.3 * (i / kPerLap);
    p.truth[static_cast<NodeId>(i)] = {r * std::cos(a), r * std::sin(a),
                                       std::remainder(a + M_PI / 2, 2 * M_PI)};
  }
  p.graph.root = 0;
  p.graph.poses[0] = p.truth[0];
  // The true relative pose from -> to plus noise (x, y, yaw drawn in that
  // order) as an edge with diagonal information 1 / variance.
  const auto noisy_edge = [&](int from, int to, EdgeKind kind, std::normal_distribution<double>& xy_noise,
                              std::normal_distribution<double>& yaw_noise, const Eigen::Vector3d& variance) {
    GraphEdge e;
    e.from = static_cast<NodeId>(from);
    e.to = static_cast<NodeId>(to);
    e.kind = kind;
    Pose2D z = Between(p.truth[e.from], p.truth[e.to]);
    z.x += xy_noise(rng);
    z.y += xy_noise(rng);
    z.yaw = std::remainder(z.yaw + yaw_noise(rng), 2 * M_PI);
    e.measurement = z;
    e.information = variance.cwiseInverse().asDiagonal();
    p.graph.edges.push_back(e);
    return z;
  };
  for (int i = 1; i < kNodes; ++i) {
    const Pose2D z = noisy_edge(i - 1, i, EdgeKind::kOdometry, xy, yaw, {0.0009, 0.0009, 0.0004});
    p.graph.poses[static_cast<NodeId>(i)] = Compose(p.graph.poses[static_cast<NodeId>(i - 1)], z);
  }
  for (int i = 0; i + kPerLap < kNodes; ++i) {
    noisy_edge(i, i + kPerLap, EdgeKind::kVisual, closure, closure, {0.0009, 0.0009, 0.0009});
  }
  return p;
}

double RmsError(const std::map<NodeId, Pose2D>& truth, const std::map<NodeId, Pose2D>& poses) {
  double sum = 0.0;
  for (const auto& [id, t] : truth) {
    const double d = Distance(t, poses.at(id));
    sum += d * d;
  }
  return std::sqrt(sum / static_cast<double>(truth.size()));
}

TEST(GraphOptimiser, ReducesPoseErrorOfNoisyLoop) {
  for (uint64_t seed : {1u, 2u, 3u}) {
    LoopProblem p = MakeLoop(seed);
    const double before = RmsError(p.truth, p.graph.poses);
    const GraphOptimiserSummary s = OptimisePoseGraph(p.graph, GraphOptimiserOptions{});
    const double after = RmsError(p.truth, p.graph.poses);
    EXPECT_TRUE(s.converged) << s.termination;
    EXPECT_LT(s.final_cost, s.initial_cost);
    EXPECT_GT(s.iterations, 0);
    EXPECT_EQ(s.residual_blocks, kEdges);
    EXPECT_EQ(s.fixed_nodes, 1);
    EXPECT_GT(before, 0.2) << "seed " << seed << ": the test needs real drift";
    std::printf("seed %d: rms position error %.3f m -> %.3f m\n", static_cast<int>(seed), before, after);
    EXPECT_LT(after, before / 4) << "seed " << seed << ": rms before " << before << " after " << after;
    EXPECT_LT(after, 0.15) << "seed " << seed;
    for (const auto& [id, pose] : p.graph.poses) {
      EXPECT_GE(pose.yaw, -M_PI);
      EXPECT_LT(pose.yaw, M_PI);
    }
  }
}

TEST(GraphOptimiser, RootIsHeldFixed) {
  LoopProblem p = MakeLoop(4);
  p.graph.root = 5;
  const Pose2D root_before = p.graph.poses.at(5);
  OptimisePoseGraph(p.graph, GraphOptimiserOptions{});
  EXPECT_EQ(p.graph.poses.at(5), root_before);
}

// A wrong loop closure (node 3 "seen" 4 m away from where it is): the robust
// losses keep the map close to the truth, plain least squares bends it.
TEST(GraphOptimiser, RobustLossResistsOutlierClosure) {
  LoopProblem base = MakeLoop(5);
  GraphEdge outlier;
  outlier.from = 3;
  outlier.to = 40;
  outlier.kind = EdgeKind::kVisual;
  outlier.measurement = {4.0, -1.0, 0.5};
  outlier.information = Eigen::Vector3d(400, 400, 400).asDiagonal();
  base.graph.edges.push_back(outlier);

  auto run = [&](GraphLoss loss) {
    LoopProblem p = base;
    GraphOptimiserOptions o;
    o.loss = loss;
    o.max_iterations = 200;
    const GraphOptimiserSummary s = OptimisePoseGraph(p.graph, o);
    EXPECT_NE(s.termination, "");
    return RmsError(p.truth, p.graph.poses);
  };
  const double plain = run(GraphLoss::kNone);
  const double huber = run(GraphLoss::kHuber);
  const double cauchy = run(GraphLoss::kCauchy);
  LoopProblem clean = MakeLoop(5);
  OptimisePoseGraph(clean.graph, GraphOptimiserOptions{});
  const double reference = RmsError(clean.truth, clean.graph.poses);
  std::printf("rms error with an outlier: none %.3f huber %.3f cauchy %.3f (no outlier %.3f)\n", plain, huber,
              cauchy, reference);
  EXPECT_GT(plain, 0.3) << "the outlier must hurt plain least squares";
  EXPECT_LT(huber, plain / 4) << "huber " << huber << " plain " << plain;
  EXPECT_LT(cauchy, plain / 4) << "cauchy " << cauchy << " plain " << plain;
  // Cauchy all but ignores the outlier: close to the map without it.
  EXPECT_LT(cauchy, 1.5 * reference + 0.01);
}

TEST(GraphOptimiser, ConsistentGraphStaysPut) {
  LoopProblem p = MakeLoop(6);
  p.graph.poses = p.truth;
  for (GraphEdge& e : p.graph.edges) e.measurement = Between(p.truth[e.from], p.truth[e.to]);
  const GraphOptimiserSummary s = OptimisePoseGraph(p.graph, GraphOptimiserOptions{});
  EXPECT_TRUE(s.converged);
  EXPECT_LT(s.initial_cost, 1e-12);
  EXPECT_LT(RmsError(p.truth, p.graph.poses), 1e-6);
}

TEST(GraphOptimiser, SecondComponentGetsItsOwnGauge) {
  LoopProblem p = MakeLoop(7);
  // An island: nodes 100 and 101 joined to each other only, and a lone node.
  p.graph.poses[100] = {50, 50, 3.0};
  p.graph.poses[101] = {52, 50, 3.0};
  p.graph.poses[200] = {-9, -9, 1.0};
  GraphEdge e;
  e.from = 100;
  e.to = 101;
  e.measurement = {1.0, 0.0, 0.0};
  p.graph.edges.push_back(e);
  const GraphOptimiserSummary s = OptimisePoseGraph(p.graph, GraphOptimiserOptions{});
  EXPECT_TRUE(s.converged) << s.termination;
  EXPECT_EQ(s.fixed_nodes, 2);
  EXPECT_EQ(p.graph.poses.at(100), (Pose2D{50, 50, 3.0}));
  EXPECT_EQ(p.graph.poses.at(200), (Pose2D{-9, -9, 1.0}));
  const Pose2D rel = Between(p.graph.poses.at(100), p.graph.poses.at(101));
  EXPECT_NEAR(rel.x, 1.0, 1e-6);
  EXPECT_NEAR(rel.y, 0.0, 1e-6);
}

TEST(GraphOptimiser, YawResidualWrapsAroundPi) {
  // Two nodes facing almost backwards (+179 deg and -179 deg): the measured
  // 2 deg turn must pull them 2 deg apart, not 358.
  PoseGraph g;
  g.root = 0;
  g.poses[0] = {0, 0, M_PI - 0.0174533};
  g.poses[1] = {-1, 0, -M_PI + 0.05};
  GraphEdge e;
  e.from = 0;
  e.to = 1;
  e.measurement = {1.0, 0.0, 2 * 0.0174533};
  g.edges.push_back(e);
  const GraphOptimiserSummary s = OptimisePoseGraph(g, GraphOptimiserOptions{});
  EXPECT_TRUE(s.converged) << s.termination;
  const Pose2D rel = Between(g.poses.at(0), g.poses.at(1));
  EXPECT_NEAR(rel.yaw, 2 * 0.0174533, 1e-6);
  EXPECT_NEAR(rel.x, 1.0, 1e-6);
  EXPECT_LT(s.final_cost, 1e-10);
}

TEST(GraphOptimiser, EmptyGraphAndNoEdges) {
  PoseGraph empty;
  EXPECT_TRUE(OptimisePoseGraph(empty, GraphOptimiserOptions{}).converged);
  PoseGraph lone;
  lone.poses[7] = {1, 2, 3};
  lone.root = 7;
  const GraphOptimiserSummary s = OptimisePoseGraph(lone, GraphOptimiserOptions{});
  EXPECT_TRUE(s.converged);
  EXPECT_EQ(s.iterations, 0);
  EXPECT_EQ(lone.poses.at(7), (Pose2D{1, 2, 3}));
}

TEST(GraphOptimiser, InvalidGraphIsDataError) {
  LoopProblem p = MakeLoop(8);
  PoseGraph dangling = p.graph;
  dangling.edges[0].to = 999;
  EXPECT_THROW(OptimisePoseGraph(dangling, GraphOptimiserOptions{}), DataError);
  PoseGraph indefinite = p.graph;
  indefinite.edges[3].information(2, 2) = -1.0;
  try {
    OptimisePoseGraph(indefinite, GraphOptimiserOptions{});
    FAIL() << "no error";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("edge 3"), std::string::npos) << e.what();
  }
  PoseGraph no_root = p.graph;
  no_root.root = 12345;
  EXPECT_THROW(OptimisePoseGraph(no_root, GraphOptimiserOptions{}), DataError);
}

TEST(GraphOptimiserOptions, FromConfigAndValidate) {
  const auto ini = config::IniFile::FromString(
      "[map_graph_optimiser]\nloss = cauchy\nloss_scale = 0.5\nmax_iterations = 30\n"
      "function_tolerance = 1e-7\nnum_threads = 2\nrobust_odometry = true\n",
      "test.ini");
  const auto o = config::LoadOptions<GraphOptimiserOptions>(ini.Section("map_graph_optimiser"));
  EXPECT_EQ(o.loss, GraphLoss::kCauchy);
  EXPECT_EQ(o.loss_scale, 0.5);
  EXPECT_EQ(o.max_iterations, 30);
  EXPECT_EQ(o.function_tolerance, 1e-7);
  EXPECT_EQ(o.num_threads, 2);
  EXPECT_TRUE(o.robust_odometry);
  EXPECT_EQ(o.gradient_tolerance, GraphOptimiserOptions{}.gradient_tolerance);

  const auto defaults = config::IniFile::FromString("[map_graph_optimiser]\n", "d.ini");
  EXPECT_EQ(config::LoadOptions<GraphOptimiserOptions>(defaults.Section("map_graph_optimiser")),
            GraphOptimiserOptions{});

  for (const char* bad : {"loss = tukey", "loss_scale = 0", "loss_scale = abc", "max_iterations = 0",
                          "max_iterations = 2.5", "function_tolerance = 1e400", "num_threads = 100"}) {
    const auto f = config::IniFile::FromString(std::string("[map_graph_optimiser]\n") + bad + "\n", "bad.ini");
    EXPECT_THROW(config::LoadOptions<GraphOptimiserOptions>(f.Section("map_graph_optimiser")), ConfigError)
        << bad;
  }
  GraphOptimiserOptions coded;
  coded.loss_scale = -1;
  ASSERT_TRUE(coded.Validate().has_value());
  EXPECT_NE(coded.Validate()->find("loss_scale"), std::string::npos);
  PoseGraph g;
  EXPECT_THROW(OptimisePoseGraph(g, coded), ConfigError);
}

}  // namespace
}  // namespace evermap::map
