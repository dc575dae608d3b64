// `.graph` files: the pose graph in MRPT's text format (the TORO / g2o
// family that mrpt::graphs::CNetworkOfPoses2DInf reads and writes:
// VERTEX_SE2 / VERTEX2, EDGE_SE2 / EDGE2, FIX lines), for MRPT's tools
// (graph-slam, the graph viewer). The file cannot say an edge's kind: every
// edge read back is an odometry edge, and edges come back ordered by
// (from, to) as MRPT stores them. The map bundle keeps the authoritative
// copy of the graph in its own container (map_bundle.h).
#pragma once

#include <optional>
#include <string>

#include "evermap/map/pose_graph.h"

namespace evermap::map {

// The first problem of a pose graph, or nullopt: non-finite pose or
// measurement, a root that is not a node (when there are nodes), an edge
// that does not join two distinct nodes, an information matrix that is not
// symmetric positive definite (or not finite).
std::optional<std::string> CheckPoseGraph(const PoseGraph& graph);

// The graph as .graph text (17 significant digits, so it reads back exactly
// up to MRPT's own angle normalisation). The root is marked with FIX.
std::string FormatGraphText(const PoseGraph& graph);

// Writes FormatGraphText(graph) to `path` atomically. DataError if the graph
// fails CheckPoseGraph; IoError if the file cannot be written.
void WriteGraphFile(const PoseGraph& graph, const std::string& path);

// Parses .graph text with MRPT's loader, then validates it (CheckPoseGraph,
// node ids must fit 32 bits, only vertex/edge/FIX lines are accepted - MRPT
// itself only warns about unknown lines and merges EQUIV nodes). DataError
// "<source_name>: ..." (with MRPT's line number where it gives one).
// Without a FIX line the root is the lowest node id.
PoseGraph ParseGraphText(const std::string& text, const std::string& source_name);

// Reads and parses a .graph file. IoError naming the file if it cannot be
// read; DataError naming it if it is malformed.
PoseGraph ReadGraphFile(const std::string& path);

}  // namespace evermap::map
