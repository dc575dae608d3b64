// The map most end-to-end tests of live operation start from: `evermap map
// build` over the shipped teach run (rawlogs/teach.rawlog), and where each of
// its nodes was taken in the world (the teach run's ground truth), to score
// localisation and navigation against. Header only.
#pragma once

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "cli.h"
#include "evermap/core/pose2d.h"
#include "evermap/map/map_bundle.h"
#include "sim_keyframes.h"
#include "test_files.h"

namespace evermap::testing {

// Builds the map at `map` with the map options of `ini` (empty: built-in
// values) and fills `nodes` (node id -> true pose); fails the test if the
// build fails or a node has no true pose.
inline void BuildTeachMap(const std::string& map, const std::string& ini, std::map<int, Pose2D>& nodes) {
  const std::string teach = (SourceDir() / "rawlogs/teach.rawlog").string();
  const auto build = EvermapWithoutLeakCheck("map build --quiet --rawlog " + ShellQuote(teach) +
                                             (ini.empty() ? "" : " --ini " + ShellQuote(ini)) + " -o " +
                                             ShellQuote(map));
  ASSERT_EQ(build.exit_code, 0) << build.err;
  const map::HybridMap hybrid = map::LoadBundle(map);
  nodes = map::testing::NodeTruePoses(hybrid, map::testing::ReadSimRawlog(teach));
  ASSERT_EQ(nodes.size(), hybrid.nodes.size());
}

}  // namespace evermap::testing
