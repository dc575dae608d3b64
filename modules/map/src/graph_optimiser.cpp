#include "evermap/map/graph_optimiser.h"

#include <ceres/autodiff_cost_function.h>
#include <ceres/autodiff_manifold.h>
#include <ceres/loss_function.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <Eigen/Cholesky>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <numeric>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/option_table.h"
#include "evermap/core/options.h"
#include "evermap/map/graph_file.h"

namespace evermap::map {
namespace {

// a wrapped into [-pi, pi) inside the cost functions (Ceres Jets); results
// are wrapped with WrapToPi.
template <typename T>
T WrapAngle(const T& a) {
  using std::floor;
  const T two_pi = T(2.0 * M_PI);
  return a - two_pi * floor((a + T(M_PI)) / two_pi);
}

// The yaw parameter: a 1-D angle whose Plus wraps, so yaws stay in range.
struct AngleManifoldFunctor {
  template <typename T>
  bool Plus(const T* x, const T* delta, T* x_plus_delta) const {
    x_plus_delta[0] = WrapAngle(x[0] + delta[0]);
    return true;
  }
  template <typename T>
  bool Minus(const T* y, const T* x, T* y_minus_x) const {
    y_minus_x[0] = WrapAngle(y[0] - x[0]);
    return true;
  }
};

// r = sqrt_info * (z (-) (p_i^-1 (+) p_j)), see the header.
class EdgeResidual {
 public:
  EdgeResidual(const Pose2D& measurement, const Eigen::Matrix3d& sqrt_information)
      : z_(measurement), sqrt_information_(sqrt_information) {}

  template <typename T>
  bool operator()(const T* position_i, const T* yaw_i, const T* position_j, const T* yaw_j,
                  T* residual) const {
    using std::cos;
    using std::sin;
    // p_i^-1 (+) p_j: node j in node i's frame.
    const T dx = position_j[0] - position_i[0];
    const T dy = position_j[1] - position_i[1];
    const T ci = cos(yaw_i[0]);
    const T si = sin(yaw_i[0]);
    const T rel_x = ci * dx + si * dy;
    const T rel_y = -si * dx + ci * dy;
    const T rel_yaw = yaw_j[0] - yaw_i[0];
    // z^-1 (+) relative: the error pose, in the measurement's frame.
    const T cz = T(std::cos(z_.yaw));
    const T sz = T(std::sin(z_.yaw));
    const T ex = rel_x - T(z_.x);
    const T ey = rel_y - T(z_.y);
    Eigen::Matrix<T, 3, 1> error;
    error << cz * ex + sz * ey, -sz * ex + cz * ey, WrapAngle(rel_yaw - T(z_.yaw));
    Eigen::Map<Eigen::Matrix<T, 3, 1>> r(residual);
    r = sqrt_information_.template cast<T>() * error;
    return true;
  }

  static ceres::CostFunction* Create(const GraphEdge& edge) {
    // Omega = L L^T, so r = L^T e gives |r|^2 = e^T Omega e.
    const Eigen::Matrix3d sqrt_information = edge.information.llt().matrixU();
    return new ceres::AutoDiffCostFunction<EdgeResidual, 3, 2, 1, 2, 1>(
        new EdgeResidual(edge.measurement, sqrt_information));
  }

 private:
  Pose2D z_;
  Eigen::Matrix3d sqrt_information_;
};

std::unique_ptr<ceres::LossFunction> MakeLoss(const GraphOptimiserOptions& options) {
  switch (options.loss) {
    case GraphLoss::kNone:
      return nullptr;
    case GraphLoss::kHuber:
      return std::make_unique<ceres::HuberLoss>(options.loss_scale);
    case GraphLoss::kCauchy:
      return std::make_unique<ceres::CauchyLoss>(options.loss_scale);
  }
  return nullptr;
}

// Union-find over node indices, for the connected components (gauge).
struct Components {
  explicit Components(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), size_t{0}); }
  size_t Find(size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void Join(size_t a, size_t b) { parent[Find(a)] = Find(b); }
  std::vector<size_t> parent;
};

}  // namespace

std::string GraphLossName(GraphLoss loss) {
  switch (loss) {
    case GraphLoss::kNone:
      return "none";
    case GraphLoss::kHuber:
      return "huber";
    case GraphLoss::kCauchy:
      return "cauchy";
  }
  return "?";
}

namespace {
const config::OptionTable<GraphOptimiserOptions>& OptimiserTable() {
  using O = GraphOptimiserOptions;
  using config::Range;
  static const config::OptionTable<O> table = {
      config::Choice("loss", &O::loss,
                     {{"none", GraphLoss::kNone},
                      {"huber", GraphLoss::kHuber},
                      {"cauchy", GraphLoss::kCauchy}}),
      config::Number("loss_scale", &O::loss_scale, Range::Positive()),
      config::Flag("robust_odometry", &O::robust_odometry),
      config::Integer("max_iterations", &O::max_iterations, Range::Closed(1, 10000)),
      config::Number("function_tolerance", &O::function_tolerance, Range::Open(0, 1)),
      config::Number("gradient_tolerance", &O::gradient_tolerance, Range::Open(0, 1)),
      config::Number("parameter_tolerance", &O::parameter_tolerance, Range::Open(0, 1)),
      config::Integer("num_threads", &O::num_threads, Range::Closed(1, 64)),
  };
  return table;
}
}  // namespace

GraphOptimiserOptions GraphOptimiserOptions::FromConfig(const config::IniSection& section) {
  return config::ReadOptions(section, OptimiserTable());
}

std::optional<std::string> GraphOptimiserOptions::Validate() const {
  return config::ValidateOptions(*this, OptimiserTable()).Error();
}

GraphOptimiserSummary OptimisePoseGraph(PoseGraph& graph, const GraphOptimiserOptions& options) {
  config::ThrowIfInvalid(options, "graph optimiser options");
  if (auto problem = CheckPoseGraph(graph)) throw DataError("pose graph: " + *problem);

  GraphOptimiserSummary result;
  if (graph.edges.empty()) {
    result.converged = true;
    result.termination = "no edges: nothing to optimise";
    return result;
  }

  // Parameters: per node a position block (x, y) and a yaw block.
  std::vector<NodeId> ids;
  ids.reserve(graph.poses.size());
  std::map<NodeId, size_t> index;
  for (const auto& [id, pose] : graph.poses) {
    index.emplace(id, ids.size());
    ids.push_back(id);
  }
  std::vector<std::array<double, 2>> positions(ids.size());
  std::vector<double> yaws(ids.size());
  for (size_t i = 0; i < ids.size(); ++i) {
    const Pose2D& p = graph.poses.at(ids[i]);
    positions[i] = {p.x, p.y};
    yaws[i] = p.yaw;
  }

  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  const std::unique_ptr<ceres::LossFunction> loss = MakeLoss(options);
  ceres::AutoDiffManifold<AngleManifoldFunctor, 1, 1> angle_manifold;

  Components components(ids.size());
  std::vector<bool> has_edge(ids.size(), false);
  for (const GraphEdge& edge : graph.edges) {
    const size_t i = index.at(edge.from);
    const size_t j = index.at(edge.to);
    ceres::LossFunction* edge_loss =
        edge.kind == EdgeKind::kOdometry && !options.robust_odometry ? nullptr : loss.get();
    problem.AddResidualBlock(EdgeResidual::Create(edge), edge_loss, positions[i].data(), &yaws[i],
                             positions[j].data(), &yaws[j]);
    components.Join(i, j);
    has_edge[i] = has_edge[j] = true;
  }
  for (size_t i = 0; i < ids.size(); ++i) {
    if (has_edge[i]) problem.SetManifold(&yaws[i], &angle_manifold);
  }

  // Gauge: hold the root's component by the root, every other component by
  // its lowest id (ids ascend, so the first member met).
  std::vector<bool> component_fixed(ids.size(), false);
  auto fix = [&](size_t i) {
    problem.SetParameterBlockConstant(positions[i].data());
    problem.SetParameterBlockConstant(&yaws[i]);
    component_fixed[components.Find(i)] = true;
    ++result.fixed_nodes;
  };
  const size_t root = index.at(graph.root);
  if (has_edge[root]) fix(root);
  for (size_t i = 0; i < ids.size(); ++i) {
    if (has_edge[i] && !component_fixed[components.Find(i)]) fix(i);
  }

  ceres::Solver::Options solver_options;
  solver_options.minimizer_type = ceres::TRUST_REGION;
  solver_options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  if (ceres::IsSparseLinearAlgebraLibraryTypeAvailable(
          solver_options.sparse_linear_algebra_library_type)) {
    solver_options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  } else {
    solver_options.linear_solver_type = ceres::DENSE_QR;
  }
  solver_options.max_num_iterations = options.max_iterations;
  solver_options.function_tolerance = options.function_tolerance;
  solver_options.gradient_tolerance = options.gradient_tolerance;
  solver_options.parameter_tolerance = options.parameter_tolerance;
  solver_options.num_threads = options.num_threads;
  solver_options.logging_type = ceres::SILENT;
  solver_options.minimizer_progress_to_stdout = false;

  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);

  result.converged = summary.termination_type == ceres::CONVERGENCE;
  result.iterations = static_cast<int>(summary.iterations.empty() ? 0 : summary.iterations.size() - 1);
  result.initial_cost = summary.initial_cost;
  result.final_cost = summary.final_cost;
  result.termination = summary.message;
  result.residual_blocks = summary.num_residual_blocks;
  if (summary.termination_type == ceres::FAILURE || summary.termination_type == ceres::USER_FAILURE) {
    result.converged = false;
    return result;  // poses untouched
  }
  for (size_t i = 0; i < ids.size(); ++i) {
    if (!has_edge[i]) continue;
    Pose2D& p = graph.poses[ids[i]];
    p.x = positions[i][0];
    p.y = positions[i][1];
    p.yaw = WrapToPi(yaws[i]);
  }
  return result;
}

}  // namespace evermap::map
