// .graph files: round trip through MRPT's text format, the TORO spelling,
// and malformed files.
#include "evermap/map/graph_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>

#include "evermap/core/error.h"
#include "test_files.h"

namespace evermap::map {
namespace {

PoseGraph RandomGraph(uint64_t seed, int nodes) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(-50, 50);
  std::uniform_real_distribution<double> ang(-M_PI, M_PI);
  std::uniform_real_distribution<double> w(1, 1000);
  PoseGraph g;
  for (int i = 0; i < nodes; ++i) g.poses[static_cast<NodeId>(3 * i + 1)] = {pos(rng), pos(rng), ang(rng)};
  g.root = 4;
  for (int i = 0; i + 1 < nodes; ++i) {
    for (int k = 1; k <= 2 && i + k < nodes; ++k) {
      GraphEdge e;
      e.from = static_cast<NodeId>(3 * i + 1);
      e.to = static_cast<NodeId>(3 * (i + k) + 1);
      e.measurement = {pos(rng) / 10, pos(rng) / 10, ang(rng)};
      Eigen::Matrix3d a = Eigen::Matrix3d::Random();
      e.information = a * a.transpose() + w(rng) * Eigen::Matrix3d::Identity();
      g.edges.push_back(e);
    }
  }
  return g;
}

double AngleDiff(double a, double b) { return std::abs(std::remainder(a - b, 2 * M_PI)); }

void ExpectSameGraph(const PoseGraph& expected, const PoseGraph& actual) {
  EXPECT_EQ(actual.root, expected.root);
  ASSERT_EQ(actual.poses.size(), expected.poses.size());
  for (const auto& [id, p] : expected.poses) {
    ASSERT_TRUE(actual.poses.contains(id)) << id;
    const Pose2D& q = actual.poses.at(id);
    EXPECT_EQ(q.x, p.x);
    EXPECT_EQ(q.y, p.y);
    EXPECT_LT(AngleDiff(q.yaw, p.yaw), 1e-12);
  }
  ASSERT_EQ(actual.edges.size(), expected.edges.size());
  std::vector<GraphEdge> sorted = expected.edges;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const GraphEdge& a, const GraphEdge& b) { return std::pair(a.from, a.to) < std::pair(b.from, b.to); });
  for (size_t i = 0; i < sorted.size(); ++i) {
    const GraphEdge& e = sorted[i];
    const GraphEdge& f = actual.edges[i];
    EXPECT_EQ(f.from, e.from);
    EXPECT_EQ(f.to, e.to);
    EXPECT_EQ(f.kind, EdgeKind::kOdometry);
    EXPECT_EQ(f.measurement.x, e.measurement.x);
    EXPECT_EQ(f.measurement.y, e.measurement.y);
    EXPECT_LT(AngleDiff(f.measurement.yaw, e.measurement.yaw), 1e-12);
    EXPECT_LT((f.information - e.information).cwiseAbs().maxCoeff(), 1e-9 * e.information.norm());
  }
}

TEST(GraphFile, RoundTripThroughMrpt) {
  testing::TempDir dir;
  const PoseGraph g = RandomGraph(11, 30);
  const std::string path = (dir / "a.graph").string();
  WriteGraphFile(g, path);
  const auto bytes = testing::ReadBytes(path);
  const std::string text(bytes.begin(), bytes.end());
  EXPECT_NE(text.find("VERTEX_SE2 1 "), std::string::npos);
  EXPECT_NE(text.find("EDGE_SE2 1 4 "), std::string::npos);
  EXPECT_NE(text.find("FIX 4"), std::string::npos);
  ExpectSameGraph(g, ReadGraphFile(path));
  // Nothing but the file itself is left in the directory.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1);
}

TEST(GraphFile, EmptyGraph) {
  testing::TempDir dir;
  WriteGraphFile(PoseGraph{}, (dir / "e.graph").string());
  const PoseGraph g = ReadGraphFile((dir / "e.graph").string());
  EXPECT_TRUE(g.poses.empty());
  EXPECT_TRUE(g.edges.empty());
}

TEST(GraphFile, ReadsToroSpellingAndDefaultsRootToLowestId) {
  const PoseGraph g = ParseGraphText(
      "# a comment\n"
      "VERTEX2 5 0 0 0\n"
      "VERTEX2 7 1 0 0.1\n"
      "\n"
      "EDGE2 5 7 1 0 0.1 100 0 0 100 0 400\n",
      "toro.graph");
  EXPECT_EQ(g.root, 5u);
  ASSERT_EQ(g.edges.size(), 1u);
  EXPECT_EQ(g.edges[0].information(2, 2), 400.0);
  EXPECT_EQ(g.edges[0].information(1, 1), 100.0);
  EXPECT_EQ(g.poses.at(7).x, 1.0);
}

TEST(GraphFile, MalformedFilesAreDataErrorsNamingTheFile) {
  const char* kCases[] = {
      "VERTEX2 1 0 0\n",                                   // too few fields
      "VERTEX2 1 0 0 0 9\n",                               // trailing field
      "VERTEX2 1 0 zero 0\n",                              // not a number
      "VERTEX2 1 0 0 0\nVERTEX2 1 1 1 1\n",                // repeated id
      "VERTEX2 1 0 0 0\nBLOB 1 2\n",                       // unknown entry
      "VERTEX2 1 0 0 0\nVERTEX2 2 0 0 0\nEQUIV 1 2\n",     // would merge nodes
      "VERTEX2 1 0 0 0\nEDGE2 1 2 1 0 0 1 0 0 1 0 1\n",    // edge to a missing node
      "VERTEX2 1 0 0 0\nVERTEX2 2 0 0 0\nEDGE2 1 2 1 0 0 1 0 0 -1 0 1\n",  // not PD
      "VERTEX2 1 0 0 0\nVERTEX2 2 0 0 0\nEDGE2 1 2 1 0 0 1 0 0 1 0\n",     // short edge
      "VERTEX2 1 nan 0 0\n",                               // non-finite
      "VERTEX2 99999999999 0 0 0\n",                       // id beyond 32 bits
      "VERTEX2 1 0 0 0\nFIX 3\n",                          // root not a node
  };
  testing::TempDir dir;
  int i = 0;
  for (const char* text : kCases) {
    const std::string path = (dir / ("bad" + std::to_string(i++) + ".graph")).string();
    std::ofstream(path) << text;
    try {
      ReadGraphFile(path);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const DataError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

TEST(GraphFile, MissingFileIsIoError) {
  testing::TempDir dir;
  EXPECT_THROW(ReadGraphFile((dir / "none.graph").string()), IoError);
}

TEST(GraphFile, InvalidGraphIsNotWritten) {
  testing::TempDir dir;
  PoseGraph g = RandomGraph(3, 4);
  g.edges[1].to = 1000;
  EXPECT_THROW(WriteGraphFile(g, (dir / "x.graph").string()), DataError);
  EXPECT_FALSE(std::filesystem::exists(dir / "x.graph"));
}

}  // namespace
}  // namespace evermap::map
