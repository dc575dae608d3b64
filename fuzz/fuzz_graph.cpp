// libFuzzer target: arbitrary bytes as `.graph` text (graph_file.h:
// ParseGraphText, MRPT's CNetworkOfPoses2DInf reader behind evermap's line
// and graph checks).
//
// Properties checked: parsing never crashes, hangs or lets anything but an
// evermap::Error escape (MRPT's own exceptions must be turned into
// DataErrors); a graph that parses passes CheckPoseGraph, and
// FormatGraphText writes it as text that parses again to the same nodes,
// root and edge endpoints.
#include <cstddef>
#include <cstdint>
#include <string>

#include "evermap/map/graph_file.h"
#include "fuzz_support.h"

namespace {

bool SameShape(const evermap::map::PoseGraph& a, const evermap::map::PoseGraph& b) {
  if (a.root != b.root || a.poses.size() != b.poses.size() || a.edges.size() != b.edges.size()) return false;
  for (auto ia = a.poses.begin(), ib = b.poses.begin(); ia != a.poses.end(); ++ia, ++ib) {
    if (ia->first != ib->first) return false;
  }
  for (size_t i = 0; i < a.edges.size(); ++i) {
    if (a.edges[i].from != b.edges[i].from || a.edges[i].to != b.edges[i].to) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace evermap::map;
  if (size > 65536) return 0;  // MRPT parses line by line; larger inputs only cost time
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto graph = evermap::fuzz::Attempt([&] { return ParseGraphText(text, "fuzz.graph"); });
  if (!graph) return 0;
  if (CheckPoseGraph(*graph)) __builtin_trap();
  const PoseGraph again = ParseGraphText(FormatGraphText(*graph), "re-formatted.graph");
  if (!SameShape(again, *graph)) __builtin_trap();
  return 0;
}
