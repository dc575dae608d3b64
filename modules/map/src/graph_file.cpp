#include "evermap/map/graph_file.h"

#include <mrpt/graphs/CNetworkOfPoses.h>
#include <mrpt/poses/CPosePDFGaussianInf.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "evermap/core/atomic_file.h"
#include "evermap/core/error.h"
#include "evermap/core/text.h"
#include "evermap/core/text_lines.h"

namespace evermap::map {
namespace {

// .graph files are text (core/text_lines.h budget); anything much larger
// than a huge map is not one, and no vertex or edge line needs 4096 bytes.
constexpr TextLimits kGraphTextLimits{uint64_t{1} << 30, 4096};

TextSource GraphTextSource() {
  return {"a .graph file", "a VERTEX2/VERTEX_SE2, EDGE2/EDGE_SE2 or FIX line", "a .graph text file"};
}

std::string EdgeName(size_t i, const GraphEdge& e) {
  return "edge " + std::to_string(i) + " (" + std::to_string(e.from) + " -> " +
         std::to_string(e.to) + ")";
}

// Rejects lines MRPT would skip with a warning (unknown keys) or reinterpret
// (EQUIV merges nodes), and vertex/edge lines with trailing fields, which
// MRPT ignores. Comment and blank lines follow MRPT's parser.
// Returns whether a FIX line is present.
bool CheckLines(const std::string& text, const std::string& source_name) {
  bool has_fix = false;
  ForEachTextLine(text, source_name, kGraphTextLimits, GraphTextSource(), [&](std::string_view line_view,
                                                                               size_t line_number) {
    const std::string line(line_view);
    const size_t start = line.find_first_not_of(" \t\r");
    if (start == std::string::npos) return;
    if (line[start] == '#' || line[start] == '%' || line.compare(start, 2, "//") == 0) return;
    std::istringstream fields(line);
    std::string key;
    fields >> key;
    size_t expected = 0;
    if (key == "VERTEX2" || key == "VERTEX_SE2" || key == "VERTEX") {
      expected = 5;
    } else if (key == "EDGE2" || key == "EDGE_SE2" || key == "EDGE" || key == "ODOMETRY") {
      expected = 12;
    } else if (key == "FIX") {
      expected = 2;
      has_fix = true;
    } else {
      throw DataError(source_name + ": line " + std::to_string(line_number) + ": unexpected entry '" +
                      ShownText(key) + "' (expected VERTEX2/VERTEX_SE2, EDGE2/EDGE_SE2 or FIX)");
    }
    size_t count = 1;
    for (std::string field; fields >> field;) ++count;
    if (count != expected) {
      throw DataError(source_name + ": line " + std::to_string(line_number) + ": " + key + " needs " +
                      std::to_string(expected) + " fields, found " + std::to_string(count));
    }
  });
  return has_fix;
}

}  // namespace

std::optional<std::string> CheckPoseGraph(const PoseGraph& graph) {
  for (const auto& [id, pose] : graph.poses) {
    if (!IsFinite(pose)) return "node " + std::to_string(id) + " has a non-finite pose";
  }
  if (!graph.poses.empty() && !graph.poses.contains(graph.root)) {
    return "the root " + std::to_string(graph.root) + " is not a node";
  }
  for (size_t i = 0; i < graph.edges.size(); ++i) {
    const GraphEdge& e = graph.edges[i];
    if (e.from == e.to || !graph.poses.contains(e.from) || !graph.poses.contains(e.to)) {
      return EdgeName(i, e) + " does not join two distinct nodes";
    }
    if (!IsFinite(e.measurement)) return EdgeName(i, e) + " has a non-finite measurement";
    const Eigen::Matrix3d& info = e.information;
    if (!info.allFinite()) return EdgeName(i, e) + " has a non-finite information matrix";
    if (!info.isApprox(info.transpose(), 1e-9) &&
        (info - info.transpose()).cwiseAbs().maxCoeff() > 1e-12) {
      return EdgeName(i, e) + " has a non-symmetric information matrix";
    }
    Eigen::LLT<Eigen::Matrix3d> llt(info);
    if (llt.info() != Eigen::Success) {
      return EdgeName(i, e) + " has an information matrix that is not positive definite";
    }
  }
  return std::nullopt;
}

std::string FormatGraphText(const PoseGraph& graph) {
  if (auto problem = CheckPoseGraph(graph)) throw DataError("pose graph: " + *problem);
  mrpt::graphs::CNetworkOfPoses2DInf network;
  for (const auto& [id, p] : graph.poses) {
    network.nodes[id] = mrpt::poses::CPose2D(p.x, p.y, p.yaw);
  }
  network.root = graph.root;
  for (const GraphEdge& e : graph.edges) {
    mrpt::math::CMatrixDouble33 info;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) info(r, c) = e.information(r, c);
    }
    const mrpt::poses::CPosePDFGaussianInf constraint(
        mrpt::poses::CPose2D(e.measurement.x, e.measurement.y, e.measurement.yaw), info);
    network.insertEdge(e.from, e.to, constraint);
  }
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  out << "# evermap pose graph: " << graph.poses.size() << " nodes, " << graph.edges.size()
      << " edges (MRPT CNetworkOfPoses2DInf text format)\n";
  network.writeAsText(out);
  return out.str();
}

void WriteGraphFile(const PoseGraph& graph, const std::string& path) {
  WriteFileAtomically(path, FormatGraphText(graph));
}

PoseGraph ParseGraphText(const std::string& text, const std::string& source_name) {
  const bool has_fix = CheckLines(text, source_name);
  mrpt::graphs::CNetworkOfPoses2DInf network;
  try {
    std::istringstream in(text);
    network.readAsText(in);
  } catch (const std::exception& e) {
    // MRPT's message holds the line and a call trace; keep its first line.
    std::string message = e.what();
    const size_t line_pos = message.find("Line ");
    if (line_pos != std::string::npos) message = message.substr(line_pos);
    message = message.substr(0, message.find('\n'));
    throw DataError(source_name + ": malformed pose graph: " + message);
  }

  PoseGraph graph;
  constexpr auto kMaxId = std::numeric_limits<NodeId>::max();
  for (const auto& [id, pose] : network.nodes) {
    if (id > kMaxId) {
      throw DataError(source_name + ": node id " + std::to_string(id) + " does not fit 32 bits");
    }
    graph.poses[static_cast<NodeId>(id)] = Pose2D{pose.x(), pose.y(), pose.phi()};
  }
  if (has_fix) {
    if (network.root > kMaxId) {
      throw DataError(source_name + ": FIX id " + std::to_string(network.root) + " does not fit 32 bits");
    }
    graph.root = static_cast<NodeId>(network.root);
    // CheckPoseGraph only asks this of a graph with nodes; a FIX of a graph
    // without any would not survive FormatGraphText (MRPT writes FIX only
    // for an existing node), so the root would change on a round trip.
    if (!graph.poses.contains(graph.root)) {
      throw DataError(source_name + ": FIX " + std::to_string(graph.root) + " is not a node");
    }
  } else {
    graph.root = graph.poses.empty() ? 0 : graph.poses.begin()->first;
  }
  for (const auto& [ids, constraint] : network.edges) {
    if (ids.first > kMaxId || ids.second > kMaxId) {
      throw DataError(source_name + ": edge " + std::to_string(ids.first) + " -> " +
                      std::to_string(ids.second) + ": node id does not fit 32 bits");
    }
    GraphEdge e;
    e.from = static_cast<NodeId>(ids.first);
    e.to = static_cast<NodeId>(ids.second);
    e.kind = EdgeKind::kOdometry;
    e.measurement = Pose2D{constraint.mean.x(), constraint.mean.y(), constraint.mean.phi()};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) e.information(r, c) = constraint.cov_inv(r, c);
    }
    graph.edges.push_back(e);
  }
  if (auto problem = CheckPoseGraph(graph)) throw DataError(source_name + ": " + *problem);
  return graph;
}

PoseGraph ReadGraphFile(const std::string& path) {
  return ParseGraphText(ReadBoundedText(path, kGraphTextLimits, GraphTextSource()), path);
}

}  // namespace evermap::map
