// Exports of the simulated office: the .3Dscene loads back with MRPT with
// one named box per non-ceiling box, the route and the place markers; the
// floor plan decodes with the contract's size and draws route and places.
#include "evermap/export/world_export.h"

#include <gtest/gtest.h>
#include <mrpt/opengl/CBox.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CSetOfLines.h>
#include <mrpt/opengl/CText.h>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <filesystem>

#include "evermap/core/error.h"
#include "test_files.h"

namespace evermap::exporting {
namespace {

const sim::World& Office() {
  static const sim::World world = sim::World::Load((testing::SourceDir() / "ini/worlds/office.ini").string());
  return world;
}

bool IsCeiling(const sim::Box& b) { return b.centre.z() - b.half_size.z() > 2.5; }

TEST(WorldExport, SceneHasTheBoxesTheRouteAndThePlaces) {
  const sim::World& world = Office();
  const sim::Scene scene = world.SceneAt(ParseIsoUtc("2026-11-03T10:00"));
  size_t boxes = 0;
  for (const sim::Box& b : scene.boxes) boxes += !IsCeiling(b);
  ASSERT_LT(boxes, scene.boxes.size()) << "the office has a ceiling";
  const testing::TempDir dir;
  const std::string path = (dir / "office.3Dscene").string();
  WriteWorldScene(world, scene, path);
  EXPECT_EQ(testing::ReadBytes(path), EncodeWorldScene(world, scene));
  mrpt::opengl::COpenGLScene gl;
  ASSERT_TRUE(gl.loadFromFile(path));
  const auto viewport = gl.getViewport("main");
  ASSERT_TRUE(viewport);
  EXPECT_EQ(viewport->size(), boxes + 1 + 2 * world.places().size());

  // In order: the boxes (named by object), the route, then marker + label per place.
  auto it = viewport->begin();
  for (const sim::Box& b : scene.boxes) {
    if (IsCeiling(b)) continue;
    auto box = std::dynamic_pointer_cast<mrpt::opengl::CBox>(*it++);
    ASSERT_TRUE(box);
    ASSERT_EQ(box->getName(), world.ObjectName(b.object_id));
    ASSERT_NEAR(box->getPoseX(), b.centre.x(), 1e-5);  // MRPT stores floats
    ASSERT_NEAR(box->getPoseZ(), b.centre.z(), 1e-5);
  }
  auto route = std::dynamic_pointer_cast<mrpt::opengl::CSetOfLines>(*it++);
  ASSERT_TRUE(route);
  EXPECT_EQ(route->getLineCount(), world.route().size());
  for (const sim::Place& place : world.places()) {
    auto marker = std::dynamic_pointer_cast<mrpt::opengl::CBox>(*it++);
    ASSERT_TRUE(marker);
    EXPECT_NEAR(marker->getPoseX(), place.xy.x(), 1e-5);
    auto label = std::dynamic_pointer_cast<mrpt::opengl::CText>(*it++);
    ASSERT_TRUE(label);
    EXPECT_EQ(label->getString(), place.name);
  }
}

TEST(WorldExport, FloorPlanDrawsTheRouteAndThePlaces) {
  const sim::World& world = Office();
  const sim::Scene scene = world.SceneAt(ParseIsoUtc("2026-11-03T10:00"));
  const double ppm = 40.0;
  const cv::Mat plan = cv::imdecode(RenderFloorPlanPng(world, scene, ppm), cv::IMREAD_COLOR);
  ASSERT_FALSE(plan.empty());
  const Eigen::Vector2d lo = world.floor_min() - Eigen::Vector2d::Constant(0.5);
  const Eigen::Vector2d hi = world.floor_max() + Eigen::Vector2d::Constant(0.5);
  EXPECT_EQ(plan.cols, static_cast<int>(std::ceil((hi.x() - lo.x()) * ppm)));
  EXPECT_EQ(plan.rows, static_cast<int>(std::ceil((hi.y() - lo.y()) * ppm)));
  auto at = [&](const Eigen::Vector2d& p) {
    return plan.at<cv::Vec3b>(static_cast<int>((hi.y() - p.y()) * ppm), static_cast<int>((p.x() - lo.x()) * ppm));
  };
  // Route nodes are red discs unless a place marker is drawn over them.
  int red = 0;
  for (const sim::RouteNode& n : world.route()) {
    const cv::Vec3b px = at(n.xy);
    red += px[2] > 180 && px[0] < 100 && px[1] < 100;
  }
  EXPECT_GE(red, static_cast<int>(world.route().size()) - 2);
  // A place's heading arrow starts at the place, in blue-orange (BGR 200, 90, 30).
  for (const sim::Place& place : world.places()) {
    const cv::Vec3b px = at(place.xy + 0.2 * Eigen::Vector2d(std::cos(place.yaw), std::sin(place.yaw)));
    EXPECT_GT(px[0], 120) << place.name << " " << px;
    EXPECT_LT(px[2], 120) << place.name << " " << px;
  }
  const testing::TempDir dir;
  WriteFloorPlanPng(world, scene, (dir / "plan.png").string(), ppm);
  EXPECT_EQ(cv::imread((dir / "plan.png").string()).cols, plan.cols);
  EXPECT_THROW(WriteFloorPlanPng(world, scene, (dir / "missing" / "p.png").string()), IoError);
  EXPECT_THROW(WriteWorldScene(world, scene, (dir / "missing" / "w.3Dscene").string()), IoError);
  EXPECT_FALSE(std::filesystem::exists(dir / "missing"));
}

}  // namespace
}  // namespace evermap::exporting
