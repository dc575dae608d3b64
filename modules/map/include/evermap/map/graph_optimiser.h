// 2D pose-graph optimisation with Ceres (the map's global level).
//
// Method: nonlinear least squares over every node's (x, y, yaw), the root
// held fixed (it defines the map frame). Each edge i -> j with measurement
// z_ij and information matrix Omega_ij contributes the residual
//
//   r_ij = Omega_ij^(1/2) * (z_ij (-) (p_i^-1 (+) p_j))
//
// where (-) is the relative pose z^-1 (+) q with its yaw wrapped into
// [-pi, pi), so a loop that turns once around does not produce a 2 pi error
// (the residual is written as an AutoDiff functor; yaws live on an angle
// manifold that wraps after every step). Omega^(1/2) is the transposed
// Cholesky factor, so |r|^2 is the Mahalanobis distance. A robust loss
// (Huber or Cauchy, scale in units of that whitened residual) bounds the
// pull of outlier edges, e.g. a wrong visual loop closure. By default it
// applies to visual edges only: odometry is the trusted backbone, and
// robustifying it too lets the large initial residuals of a drifted loop
// look like outliers. The normal
// equations are solved by sparse Cholesky (Levenberg-Marquardt).
//
// Gauge: the root fixes the frame of its connected component; every other
// component of the graph (nodes not linked to the root by any chain of
// edges) has its lowest node id held fixed. Nodes without edges are left
// unchanged.
#pragma once

#include <optional>
#include <string>

#include "evermap/map/pose_graph.h"

namespace evermap::config {
class IniSection;
}

namespace evermap::map {

enum class GraphLoss { kNone, kHuber, kCauchy };

struct GraphOptimiserOptions {
  GraphLoss loss = GraphLoss::kHuber;  // key loss: none | huber | cauchy
  double loss_scale = 3.0;             // key loss_scale, > 0 (whitened residual units)
  bool robust_odometry = false;        // key robust_odometry: loss on odometry edges too
  int max_iterations = 100;            // key max_iterations, [1, 10000]
  double function_tolerance = 1e-9;    // key function_tolerance, (0, 1)
  double gradient_tolerance = 1e-10;   // key gradient_tolerance, (0, 1)
  double parameter_tolerance = 1e-8;   // key parameter_tolerance, (0, 1)
  int num_threads = 1;                 // key num_threads, [1, 64]

  // Section [map_graph_optimiser]; every key optional.
  static GraphOptimiserOptions FromConfig(const config::IniSection& section);
  std::optional<std::string> Validate() const;
  friend bool operator==(const GraphOptimiserOptions&, const GraphOptimiserOptions&) = default;
};

struct GraphOptimiserSummary {
  bool converged = false;     // Ceres reported CONVERGENCE
  int iterations = 0;         // Levenberg-Marquardt iterations
  double initial_cost = 0.0;  // 0.5 * sum of (robustified) squared residuals
  double final_cost = 0.0;
  std::string termination;    // Ceres' message (why it stopped)
  int residual_blocks = 0;    // edges in the problem
  int fixed_nodes = 0;        // root + one per further connected component
};

// "none", "huber", "cauchy".
std::string GraphLossName(GraphLoss loss);

// Optimises graph.poses in place (the root and every node without edges are
// not moved; yaws come back in [-pi, pi)). DataError if the graph is invalid
// (CheckPoseGraph in graph_file.h); ConfigError if the options are. An empty
// graph or one without edges returns converged = true, 0 iterations. If
// Ceres fails outright (e.g. a numerical failure) the poses are left as they
// were and converged is false.
GraphOptimiserSummary OptimisePoseGraph(PoseGraph& graph, const GraphOptimiserOptions& options);

}  // namespace evermap::map
