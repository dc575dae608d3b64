// Exports of a place's temporal map on a synthetic place with a weekday
// object (tests/support/synthetic_place.h): the .bt reads back with
// liboctomap cell by cell, the PNG slice and dynamics image decode and show
// the predicted cells where the contract says, the .3Dscene loads back with
// MRPT holding exactly the occupied cells.
#include "evermap/export/temporal_export.h"

#include <gtest/gtest.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CPointCloudColoured.h>
#include <octomap/OcTree.h>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "evermap/core/error.h"
#include "evermap/temporal/place_map.h"
#include "synthetic_place.h"
#include "test_files.h"

namespace evermap::exporting {
namespace {

using temporal::testing::Monday;
using temporal::testing::SyntheticScan;

// Two weeks of hourly scans of the synthetic place, 0.25 m cells.
const temporal::PlaceMap& Place() {
  static const temporal::PlaceMap map = [] {
    temporal::OctreeOptions o;
    o.resolution_m = 0.25;
    o.max_order = 4;
    temporal::PlaceMapBuilder b({"lab", {}}, o);
    for (int h = 0; h < 14 * 24; ++h) {
      const Ticks t = Monday() + Ticks{h} * 3600 * kTicksPerSecond;
      const temporal::Cloud pts = SyntheticScan(t);
      b.Insert(t, Eigen::Vector3f(0, 0, 1), pts);
    }
    return b.Finish();
  }();
  return map;
}

std::vector<float> PredictAt(const std::string& when) {
  return Place().PredictAll(temporal::ToUnixSeconds(ParseIsoUtc(when)), 4);
}

using Key3 = std::tuple<int, int, int>;

// The cells by key, and the x-y key range and upscale factor the images use.
struct Cells {
  std::map<Key3, temporal::CellView> by_key;
  int min_x = 65535, max_x = 0, min_y = 65535, max_y = 0, scale = 1;
};

Cells CellsOf(const temporal::PlaceMap& place) {
  Cells c;
  place.ForEachCell([&](const temporal::CellView& v) {
    c.by_key[{v.key.x, v.key.y, v.key.z}] = v;
    c.min_x = std::min<int>(c.min_x, v.key.x);
    c.max_x = std::max<int>(c.max_x, v.key.x);
    c.min_y = std::min<int>(c.min_y, v.key.y);
    c.max_y = std::max<int>(c.max_y, v.key.y);
  });
  const int n = std::max(c.max_x - c.min_x + 1, c.max_y - c.min_y + 1);
  c.scale = std::max(1, (400 + n - 1) / n);
  return c;
}

// The pixel at the centre of the image cell of key column (kx, ky).
cv::Vec3b PixelOf(const cv::Mat& image, const Cells& c, int kx, int ky) {
  return image.at<cv::Vec3b>((c.max_y - ky) * c.scale + c.scale / 2, (kx - c.min_x) * c.scale + c.scale / 2);
}

TEST(TemporalExport, ForEachCellVisitsEveryCellOnceWithItsCentre) {
  const temporal::PlaceMap& m = Place();
  std::set<uint32_t> seen;
  m.ForEachCell([&](const temporal::CellView& v) {
    ASSERT_LT(v.index, m.cell_count());
    EXPECT_TRUE(seen.insert(v.index).second);
    EXPECT_EQ(m.AxisKey(v.centre_m.x()), v.key.x);
    EXPECT_EQ(m.AxisKey(v.centre_m.y()), v.key.y);
    EXPECT_EQ(m.AxisKey(v.centre_m.z()), v.key.z);
  });
  EXPECT_EQ(seen.size(), m.cell_count());
  EXPECT_EQ(m.resolution_m(), 0.25);
}

TEST(TemporalExport, BtRoundTripsThroughLibOctomap) {
  const temporal::PlaceMap& m = Place();
  const std::vector<float> p = PredictAt("2026-11-17T10:00");
  const std::vector<uint8_t> bytes = EncodeOctomapBt(m, p);
  std::istringstream in(std::string(bytes.begin(), bytes.end()), std::ios::binary);
  octomap::OcTree back(0.1);
  ASSERT_TRUE(back.readBinary(in));
  EXPECT_DOUBLE_EQ(back.getResolution(), 0.25);
  uint64_t checked = 0, occupied = 0;
  m.ForEachCell([&](const temporal::CellView& v) {
    const octomap::OcTreeNode* node = back.search(octomap::OcTreeKey(v.key.x, v.key.y, v.key.z));
    ASSERT_NE(node, nullptr);
    const bool occ = back.isNodeOccupied(node);
    ASSERT_EQ(occ, p[v.index] >= 0.5f);
    occupied += occ;
    ++checked;
  });
  EXPECT_EQ(checked, m.cell_count());
  const temporal::CellCounts counts = temporal::CountCells(p);
  EXPECT_EQ(occupied, counts.occupied);
  EXPECT_GT(counts.occupied, 0u);
  EXPECT_GT(counts.free, 0u);

  const testing::TempDir dir;
  const temporal::CellCounts written = WriteOctomapBt(m, p, (dir / "lab.bt").string());
  EXPECT_EQ(written.occupied, counts.occupied);
  EXPECT_EQ(testing::ReadBytes(dir / "lab.bt"), bytes);
}

TEST(TemporalExport, SliceShowsThePredictionAtItsHeight) {
  const temporal::PlaceMap& m = Place();
  const Cells c = CellsOf(m);
  const double z = 1.1;
  const int kz = m.AxisKey(z);
  const int box_x = m.AxisKey(2.1), wall_x = m.AxisKey(4.1), y0 = m.AxisKey(0.1);
  for (const auto& [when, box_occupied] : {std::pair{"2026-11-17T10:00", true}, std::pair{"2026-11-18T02:00", false}}) {
    SCOPED_TRACE(when);
    const std::vector<float> p = PredictAt(when);
    const cv::Mat image = cv::imdecode(RenderSlicePng(m, p, z), cv::IMREAD_COLOR);
    ASSERT_FALSE(image.empty());
    const int w = c.max_x - c.min_x + 1, h = c.max_y - c.min_y + 1;
    EXPECT_EQ(image.cols, std::max(w * c.scale, 420));
    EXPECT_EQ(image.rows, h * c.scale + 24);  // the legend band below
    EXPECT_GE(std::max(w, h) * c.scale, 400);
    // Every cell column at the slice height is grey by its p.
    int checked = 0;
    for (int kx = c.min_x; kx <= c.max_x; ++kx) {
      for (int ky = c.min_y; ky <= c.max_y; ++ky) {
        const auto it = c.by_key.find({kx, ky, kz});
        const cv::Vec3b px = PixelOf(image, c, kx, ky);
        if (it == c.by_key.end()) {
          ASSERT_EQ(px, cv::Vec3b(160, 90, 60)) << kx << " " << ky;  // not in the map
          continue;
        }
        const int v = static_cast<int>(std::lround(255.0 * (1.0 - p[it->second.index])));
        ASSERT_EQ(px, cv::Vec3b(v, v, v)) << kx << " " << ky;
        ++checked;
      }
    }
    EXPECT_GT(checked, 20);
    // The weekday box is black on Tuesday morning and white at night; the wall is black.
    const cv::Vec3b box = PixelOf(image, c, box_x, y0);
    EXPECT_EQ(box[0] < 128, box_occupied) << box;
    EXPECT_LT(PixelOf(image, c, wall_x, m.AxisKey(0.9))[0], 20);
    // The legend band holds the swatches: black, white and blue-grey.
    int legend_dark = 0;
    for (int u = 0; u < image.cols; ++u) legend_dark += image.at<cv::Vec3b>(h * c.scale + 12, u) == cv::Vec3b(0, 0, 0);
    EXPECT_GE(legend_dark, 12);
  }
}

TEST(TemporalExport, DynamicsColoursColumnsByTheirStrongestCell) {
  const temporal::PlaceMap& m = Place();
  const Cells c = CellsOf(m);
  const cv::Mat image = cv::imdecode(RenderDynamicsPng(m), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.rows, (c.max_y - c.min_y + 1) * c.scale + 44);
  const cv::Vec3b kStatic(90, 90, 90), kUnknown(0, 0, 0);
  std::set<std::pair<int, int>> columns, dynamic_columns;
  for (const auto& [key, v] : c.by_key) {
    columns.insert({std::get<0>(key), std::get<1>(key)});
    if (!m.cells().ComponentsOf(v.index).empty()) dynamic_columns.insert({std::get<0>(key), std::get<1>(key)});
  }
  ASSERT_FALSE(dynamic_columns.empty());
  int unknown = 0;
  for (int kx = c.min_x; kx <= c.max_x; ++kx) {
    for (int ky = c.min_y; ky <= c.max_y; ++ky) {
      const cv::Vec3b px = PixelOf(image, c, kx, ky);
      if (!columns.count({kx, ky})) {
        ASSERT_EQ(px, kUnknown);
        ++unknown;
      } else if (dynamic_columns.count({kx, ky})) {
        ASSERT_NE(px, kStatic);
        ASSERT_NE(px, kUnknown);
      } else {
        ASSERT_EQ(px, kStatic);
      }
    }
  }
  EXPECT_GT(unknown, 0);
  // The box changes daily: its column is green (hue of a 1-day period), not red (2 h) or blue (1 week).
  const cv::Vec3b box = PixelOf(image, c, m.AxisKey(2.1), m.AxisKey(0.1));
  EXPECT_GT(box[1], box[2]) << box;
  EXPECT_GT(box[1], box[0]) << box;
}

TEST(TemporalExport, SceneHoldsTheOccupiedCellsAndTheAxes) {
  const temporal::PlaceMap& m = Place();
  const std::vector<float> p = PredictAt("2026-11-17T10:00");
  const testing::TempDir dir;
  const std::string path = (dir / "lab.3Dscene").string();
  WritePlaceScene(m, p, path);
  EXPECT_EQ(testing::ReadBytes(path), EncodePlaceScene(m, p));
  mrpt::opengl::COpenGLScene scene;
  ASSERT_TRUE(scene.loadFromFile(path));
  const auto viewport = scene.getViewport("main");
  ASSERT_TRUE(viewport);
  ASSERT_EQ(viewport->size(), 2u);
  auto cloud = std::dynamic_pointer_cast<mrpt::opengl::CPointCloudColoured>(*viewport->begin());
  ASSERT_TRUE(cloud);
  EXPECT_FLOAT_EQ(cloud->getPointSize(), 10.0f);
  std::set<Key3> occupied;
  m.ForEachCell([&](const temporal::CellView& v) {
    if (p[v.index] >= 0.5f) occupied.insert({v.key.x, v.key.y, v.key.z});
  });
  ASSERT_EQ(cloud->size(), occupied.size());
  for (size_t i = 0; i < cloud->size(); ++i) {
    const auto q = cloud->getPoint3Df(i);
    ASSERT_EQ(occupied.count({m.AxisKey(q.x), m.AxisKey(q.y), m.AxisKey(q.z)}), 1u) << i;
  }
}

TEST(TemporalExport, WrongPredictionSizeAndUnwritablePathsAreErrors) {
  const temporal::PlaceMap& m = Place();
  const std::vector<float> short_p(m.cell_count() - 1, 0.5f);
  EXPECT_THROW(EncodeOctomapBt(m, short_p), UsageError);
  EXPECT_THROW(RenderSlicePng(m, short_p, 1.0), UsageError);
  EXPECT_THROW(EncodePlaceScene(m, short_p), UsageError);
  const std::vector<float> p = PredictAt("2026-11-17T10:00");
  const testing::TempDir dir;
  EXPECT_THROW(WriteOctomapBt(m, p, (dir / "missing" / "a.bt").string()), IoError);
  EXPECT_THROW(WriteSlicePng(m, p, 1.0, (dir / "missing" / "a.png").string()), IoError);
  EXPECT_THROW(WriteDynamicsPng(m, (dir / "missing" / "d.png").string()), IoError);
  EXPECT_THROW(WritePlaceScene(m, p, (dir / "missing" / "a.3Dscene").string()), IoError);
  EXPECT_FALSE(std::filesystem::exists(dir / "missing"));
}

TEST(TemporalExport, EmptyPlaceExports) {
  const temporal::PlaceMap empty({"nothing", {}}, 0.5);
  const std::vector<float> p;
  EXPECT_FALSE(cv::imdecode(RenderSlicePng(empty, p, 1.0), cv::IMREAD_COLOR).empty());
  EXPECT_FALSE(cv::imdecode(RenderDynamicsPng(empty), cv::IMREAD_COLOR).empty());
  std::istringstream in(
      [&] {
        const std::vector<uint8_t> b = EncodeOctomapBt(empty, p);
        return std::string(b.begin(), b.end());
      }(),
      std::ios::binary);
  octomap::OcTree back(0.1);
  ASSERT_TRUE(back.readBinary(in));
  EXPECT_EQ(back.size(), 0u);
}

}  // namespace
}  // namespace evermap::exporting
