// Map exports: JSON content, the PNG top view decodes with the expected size
// and draws the nodes, the .3Dscene loads back with MRPT with one object per
// element and the features on their spheres, the .graph reads back.
#include "evermap/export/map_export.h"

#include <gtest/gtest.h>
#include <mrpt/opengl/CBox.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CPointCloudColoured.h>
#include <mrpt/opengl/CSetOfLines.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <filesystem>

#include "evermap/core/error.h"
#include "evermap/map/graph_file.h"
#include "store_fixtures.h"
#include "test_files.h"

namespace evermap::exporting {
namespace {

map::HybridMap TestMap() {
  return testing::MakeSyntheticMap({.nodes = 5, .features_per_node = 40, .days = 4, .seed = 41});
}

TEST(MapExport, JsonSummaryContent) {
  const map::HybridMap m = TestMap();
  const auto j = nlohmann::json::parse(MapSummaryJson(m));
  EXPECT_EQ(j.at("format"), "evermap map summary");
  EXPECT_EQ(j.at("teach_source"), m.teach_source);
  EXPECT_EQ(j.at("applied_days").size(), m.applied_days.size());
  EXPECT_EQ(j.at("root"), m.graph.root);
  ASSERT_EQ(j.at("nodes").size(), m.nodes.size());
  auto node_it = m.nodes.begin();
  for (const auto& jn : j.at("nodes")) {
    const map::MapNode& n = node_it->second;
    const evermap::Pose2D& p = m.graph.poses.at(n.id);
    EXPECT_EQ(jn.at("id"), n.id);
    EXPECT_DOUBLE_EQ(jn.at("pose").at("x").get<double>(), p.x);
    EXPECT_NEAR(jn.at("pose").at("yaw_deg").get<double>(), p.yaw * 180 / M_PI, 1e-9);
    const size_t ltm = n.adaptive.memory().Count(memory::Store::kLongTerm);
    const size_t stm = n.adaptive.memory().Count(memory::Store::kShortTerm);
    EXPECT_EQ(jn.at("ltm"), ltm);
    EXPECT_EQ(jn.at("stm"), stm);
    EXPECT_GT(stm, 0u);
    EXPECT_EQ(jn.at("static_features"), n.static_view.size());
    size_t per_stage = 0;
    for (const auto& c : jn.at("ltm_per_stage")) per_stage += c.get<size_t>();
    EXPECT_EQ(per_stage, ltm);
    EXPECT_EQ(jn.at("ltm_per_stage").size(), 7u);
    EXPECT_EQ(jn.at("stm_per_stage").size(), 3u);
    ASSERT_EQ(jn.at("days").size(), n.days.size());
    EXPECT_EQ(jn.at("days")[3].at("added"), n.days[3].added);
    EXPECT_EQ(jn.at("days")[3].at("ltm"), n.days[3].ltm_size);
    ++node_it;
  }
  ASSERT_EQ(j.at("edges").size(), m.graph.edges.size());
  size_t visual = 0;
  for (size_t i = 0; i < m.graph.edges.size(); ++i) {
    const auto& je = j.at("edges")[i];
    EXPECT_EQ(je.at("from"), m.graph.edges[i].from);
    EXPECT_EQ(je.at("kind"), m.graph.edges[i].kind == map::EdgeKind::kVisual ? "visual" : "odometry");
    EXPECT_EQ(je.at("information")[0][1].get<double>(), m.graph.edges[i].information(0, 1));
    visual += je.at("kind") == "visual";
  }
  EXPECT_GT(visual, 0u);
}

TEST(MapExport, PngTopView) {
  testing::TempDir dir;
  const map::HybridMap m = TestMap();
  const std::string path = (dir / "top.png").string();
  WriteTopViewPng(m, path);
  const cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  const TopViewSize size = ComputeTopViewSize(m);
  EXPECT_EQ(image.cols, size.width);
  EXPECT_EQ(image.rows, size.height);
  EXPECT_EQ(size.pixels_per_m, 60.0);
  // Every node centre is drawn in the node colour (red in BGR).
  double min_x = 1e9, max_y = -1e9, max_x = -1e9, min_y = 1e9;
  for (const auto& [id, p] : m.graph.poses) {
    min_x = std::min(min_x, p.x);
    max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y);
    max_y = std::max(max_y, p.y);
  }
  const double cx = (min_x + max_x) / 2, cy = (min_y + max_y) / 2;
  const double left = cx - std::max(1.0, (max_x - min_x) / 2), top = cy + std::max(1.0, (max_y - min_y) / 2);
  for (const auto& [id, p] : m.graph.poses) {
    const int u = static_cast<int>(std::lround(60 + (p.x - left) * 60));
    const int v = static_cast<int>(std::lround(80 + (top - p.y) * 60));
    const cv::Vec3b bgr = image.at<cv::Vec3b>(v, u);
    EXPECT_GT(bgr[2], 150) << "node " << id;
    EXPECT_LT(bgr[1], 100) << "node " << id;
  }
  int drawn = 0;
  for (int v = 0; v < image.rows; ++v) {
    for (int u = 0; u < image.cols; ++u) drawn += image.at<cv::Vec3b>(v, u) != cv::Vec3b(255, 255, 255);
  }
  EXPECT_GT(drawn, image.rows * image.cols / 50);
  // A scale that would not fit is reduced to max_size_px.
  TopViewOptions small;
  small.max_size_px = 300;
  const TopViewSize fitted = ComputeTopViewSize(m, small);
  EXPECT_LE(std::max(fitted.width, fitted.height), 301);
  EXPECT_LT(fitted.pixels_per_m, 60.0);
  const cv::Mat decoded = cv::imdecode(RenderTopViewPng(m, small), cv::IMREAD_COLOR);
  EXPECT_EQ(decoded.cols, fitted.width);
}

TEST(MapExport, SceneLoadsBackWithMrpt) {
  testing::TempDir dir;
  const map::HybridMap m = TestMap();
  const std::string path = (dir / "map.3Dscene").string();
  SceneExportOptions options;
  WriteMapScene(m, path, options);
  mrpt::opengl::COpenGLScene scene;
  ASSERT_TRUE(scene.loadFromFile(path));
  const auto viewport = scene.getViewport("main");
  ASSERT_TRUE(viewport);
  EXPECT_EQ(viewport->size(), SceneObjectCount(m));
  EXPECT_EQ(viewport->size(), 2 + 3 * m.nodes.size());

  auto odometry = std::dynamic_pointer_cast<mrpt::opengl::CSetOfLines>(scene.getByName("odometry edges"));
  auto visual = std::dynamic_pointer_cast<mrpt::opengl::CSetOfLines>(scene.getByName("visual edges"));
  ASSERT_TRUE(odometry && visual);
  size_t visual_edges = 0;
  for (const auto& e : m.graph.edges) visual_edges += e.kind == map::EdgeKind::kVisual;
  EXPECT_EQ(visual->getLineCount(), visual_edges);
  EXPECT_EQ(odometry->getLineCount(), m.graph.edges.size() - visual_edges);

  for (const auto& [id, node] : m.nodes) {
    ASSERT_TRUE(scene.getByName("node " + std::to_string(id))) << id;
    auto cloud = std::dynamic_pointer_cast<mrpt::opengl::CPointCloudColoured>(
        scene.getByName("features " + std::to_string(id)));
    ASSERT_TRUE(cloud) << id;
    EXPECT_EQ(cloud->size(), node.adaptive.memory().size()) << "LTM + STM points";
    const evermap::Pose2D& p = m.graph.poses.at(id);
    // Every point on the sphere around the node's camera; the first stored
    // feature where its bearing, turned by the yaw, points.
    for (size_t i = 0; i < cloud->size(); ++i) {
      const auto q = cloud->getPoint3Df(i);
      const double d = std::hypot(q.x - p.x, q.y - p.y, q.z - options.camera_height_m);
      ASSERT_NEAR(d, options.sphere_radius_m, 1e-5);
    }
    const Eigen::Vector3d b = node.adaptive.features().bearings()[0];
    const auto q = cloud->getPoint3Df(0);
    EXPECT_NEAR(q.x, p.x + 0.5 * (std::cos(p.yaw) * b.x() - std::sin(p.yaw) * b.y()), 1e-5);
    EXPECT_NEAR(q.y, p.y + 0.5 * (std::sin(p.yaw) * b.x() + std::cos(p.yaw) * b.y()), 1e-5);
  }
  // Without STM, only the LTM features.
  SceneExportOptions ltm_only;
  ltm_only.include_stm = false;
  WriteMapScene(m, path, ltm_only);
  ASSERT_TRUE(scene.loadFromFile(path));
  const auto& first = m.nodes.begin()->second;
  auto cloud = std::dynamic_pointer_cast<mrpt::opengl::CPointCloudColoured>(
      scene.getByName("features " + std::to_string(first.id)));
  ASSERT_TRUE(cloud);
  EXPECT_EQ(cloud->size(), first.adaptive.memory().Count(memory::Store::kLongTerm));
}

TEST(MapExport, GraphAndFailures) {
  testing::TempDir dir;
  const map::HybridMap m = TestMap();
  WriteMapGraph(m, (dir / "m.graph").string());
  const map::PoseGraph g = map::ReadGraphFile((dir / "m.graph").string());
  EXPECT_EQ(g.poses.size(), m.nodes.size());
  EXPECT_EQ(g.edges.size(), m.graph.edges.size());
  // Unwritable destinations are IoErrors and leave nothing behind.
  EXPECT_THROW(WriteMapJson(m, (dir / "missing" / "m.json").string()), IoError);
  EXPECT_THROW(WriteTopViewPng(m, (dir / "missing" / "m.png").string()), IoError);
  EXPECT_THROW(WriteMapScene(m, (dir / "missing" / "m.3Dscene").string()), IoError);
  EXPECT_FALSE(std::filesystem::exists(dir / "missing"));
}

TEST(MapExport, EmptyMapExports) {
  testing::TempDir dir;
  const map::HybridMap empty;
  EXPECT_EQ(nlohmann::json::parse(MapSummaryJson(empty)).at("nodes").size(), 0u);
  EXPECT_FALSE(cv::imdecode(RenderTopViewPng(empty), cv::IMREAD_COLOR).empty());
  WriteMapScene(empty, (dir / "e.3Dscene").string());
  mrpt::opengl::COpenGLScene scene;
  ASSERT_TRUE(scene.loadFromFile((dir / "e.3Dscene").string()));
  EXPECT_EQ(scene.getViewport("main")->size(), 2u);
}

TEST(MapExport, InfoJsonDescribesNodesAsTheSummaryDoes) {
  const map::HybridMap m = TestMap();
  map::BundleManifest manifest;
  manifest.saved_utc = "2026-11-03T00:00:00Z";
  manifest.files = {{"map.evmm", 10, "ab"}, {"nodes.evmn", 32, "cd"}};
  const auto info = nlohmann::json::parse(MapInfoJson(m, manifest, "office.evmap"));
  const auto summary = nlohmann::json::parse(MapSummaryJson(m));
  EXPECT_EQ(info.at("format"), "evermap map info");
  EXPECT_EQ(info.at("version"), 1);
  EXPECT_EQ(info.at("map"), "office.evmap");
  EXPECT_EQ(info.at("nodes"), m.nodes.size());
  EXPECT_EQ(info.at("total_bytes"), 42u);
  EXPECT_EQ(info.at("files").at("nodes.evmn").at("size"), 32u);
  // One schema per object: every node reads the same in both documents.
  EXPECT_EQ(info.at("node_table"), summary.at("nodes"));
  EXPECT_TRUE(info.at("node_table")[0].at("pose").contains("yaw_deg"));
}

TEST(MapExport, InvalidOptionsAreRefused) {
  const map::HybridMap m = TestMap();
  TopViewOptions top;
  top.pixels_per_m = 0.0;
  EXPECT_EQ(top.Validate(), "pixels_per_m = 0: must be a number in (0, 10000]");
  EXPECT_THROW(RenderTopViewPng(m, top), ConfigError);
  top = TopViewOptions{};
  top.margin_px = -1;
  EXPECT_TRUE(top.Validate().has_value());
  SceneExportOptions scene;
  EXPECT_FALSE(scene.Validate().has_value());
  scene.sphere_radius_m = -0.5;
  EXPECT_EQ(scene.Validate(), "sphere_radius_m = -0.5: must be a number in (0, 100]");
  EXPECT_THROW(EncodeMapScene(m, scene), ConfigError);
}

}  // namespace
}  // namespace evermap::exporting
