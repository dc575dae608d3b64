// Synthetic hybrid maps for the map store, export and benchmark programs:
// nodes on a path with real SphericalViews (random keypoints, random 32-byte
// ORB-like descriptors), adaptive views with memory states from simulated
// daily updates, day records and a pose graph with odometry and visual edges.
// Deterministic for a given seed.
#pragma once

#include <cstdint>

#include "evermap/map/hybrid_map.h"

namespace evermap::testing {

struct SyntheticMapSpec {
  int nodes = 5;
  int features_per_node = 40;
  int days = 3;        // daily updates applied to every node
  uint64_t seed = 1;
};

map::HybridMap MakeSyntheticMap(const SyntheticMapSpec& spec);

}  // namespace evermap::testing
