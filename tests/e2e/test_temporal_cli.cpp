// `evermap temporal build | predict | localise | info` end to end on patrol
// rawlogs recorded by `evermap sim record` (two training days and a test
// day, small panoramas so the recording is quick), and their errors. The
// exports of `predict` are decoded and checked for content: the PNGs with
// OpenCV, the .3Dscene with MRPT's COpenGLScene.
#include <gtest/gtest.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CPointCloudColoured.h>
#include <mrpt/opengl/CSetOfObjects.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli.h"

namespace evermap::testing {
namespace {

std::string Q(const std::filesystem::path& p) { return ShellQuote(p.string()); }
std::string Ini(const std::string& name) { return Q(SourceDir() / "ini" / name); }

// Pixels of a map image above its legend band (the exports draw the map at
// the top left and a white legend band of `legend_rows` below it).
struct MapArea {
  cv::Mat map;  // rows above the legend
  int legend_rows = 0;
};

MapArea ReadMapPng(const std::filesystem::path& path, int legend_rows) {
  MapArea a;
  a.legend_rows = legend_rows;
  const cv::Mat image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  EXPECT_FALSE(image.empty()) << path;
  EXPECT_EQ(image.type(), CV_8UC3) << path;
  EXPECT_GT(image.rows, legend_rows) << path;
  if (image.empty() || image.type() != CV_8UC3 || image.rows <= legend_rows) return a;
  a.map = image(cv::Rect(0, 0, image.cols, image.rows - legend_rows)).clone();
  return a;
}

// Colours of the PNG slice of `temporal predict --png` (documented in
// export/temporal_export.h): occupied black, free white, grey by p in
// between, no cell (160, 90, 60) BGR.
struct SliceColours {
  size_t occupied = 0;  // p >= 0.5: grey level <= 127
  size_t free = 0;      // p < 0.5: grey level > 127
  size_t unknown = 0;
  size_t other = 0;     // none of the documented colours
};

SliceColours CountSliceColours(const cv::Mat& map) {
  SliceColours c;
  for (int y = 0; y < map.rows; ++y) {
    for (int x = 0; x < map.cols; ++x) {
      const cv::Vec3b bgr = map.at<cv::Vec3b>(y, x);
      if (bgr == cv::Vec3b(160, 90, 60)) {
        ++c.unknown;
      } else if (bgr[0] == bgr[1] && bgr[1] == bgr[2]) {
        (bgr[0] <= 127 ? c.occupied : c.free)++;
      } else {
        ++c.other;
      }
    }
  }
  return c;
}

// Colours of the dynamics PNG of `temporal predict --dynamics` (same
// header): unknown black, static (90, 90, 90), dynamic columns a saturated
// hue.
struct DynamicsColours {
  size_t unknown = 0;
  size_t static_cells = 0;
  size_t dynamic = 0;
  size_t margin = 0;  // white: right of a map narrower than the legend
  size_t other = 0;   // none of the above
};

DynamicsColours CountDynamicsColours(const cv::Mat& map) {
  DynamicsColours c;
  for (int y = 0; y < map.rows; ++y) {
    for (int x = 0; x < map.cols; ++x) {
      const cv::Vec3b bgr = map.at<cv::Vec3b>(y, x);
      const int hi = std::max({bgr[0], bgr[1], bgr[2]}), lo = std::min({bgr[0], bgr[1], bgr[2]});
      if (bgr == cv::Vec3b(0, 0, 0)) {
        ++c.unknown;
      } else if (bgr == cv::Vec3b(90, 90, 90)) {
        ++c.static_cells;
      } else if (bgr == cv::Vec3b(255, 255, 255)) {
        ++c.margin;
      } else if (hi - lo >= 40) {
        ++c.dynamic;
      } else {
        ++c.other;
      }
    }
  }
  return c;
}

// The number after `key` in `text` (-1 if absent).
long long NumberAfter(const std::string& text, const std::string& key) {
  const size_t at = text.find(key);
  long long v = -1;
  if (at == std::string::npos || std::sscanf(text.c_str() + at + key.size(), "%lld", &v) != 1) return -1;
  return v;
}

// The PNG slice: the documented colours and nothing else in the map area;
// a slice through a room has occupied, free and unmapped cells.
void ExpectSlicePng(const std::filesystem::path& path) {
  const MapArea a = ReadMapPng(path, 24);
  ASSERT_FALSE(a.map.empty()) << path;
  EXPECT_GE(a.map.cols, 420) << "the legend is at least 420 px wide";
  const SliceColours c = CountSliceColours(a.map);
  std::printf("%s: %d x %d map px, occupied %zu, free %zu (with the white margin), unknown %zu\n",
              path.filename().c_str(), a.map.cols, a.map.rows, c.occupied, c.free, c.unknown);
  EXPECT_GT(c.occupied, 0u) << path;
  EXPECT_GT(c.free, 0u) << path;
  EXPECT_GT(c.unknown, 0u) << path;
  EXPECT_EQ(c.other, 0u) << path;
}

// The dynamics PNG: the same map area as the slice (same cells, same scale),
// its documented colours only.
void ExpectDynamicsPng(const std::filesystem::path& path, const std::filesystem::path& slice_path) {
  const MapArea a = ReadMapPng(path, 44), slice = ReadMapPng(slice_path, 24);
  ASSERT_FALSE(a.map.empty()) << path;
  EXPECT_EQ(a.map.size(), slice.map.size()) << "dynamics and slice PNGs cover different areas";
  const DynamicsColours c = CountDynamicsColours(a.map);
  std::printf("%s: unknown %zu, static %zu, dynamic %zu, other %zu px\n", path.filename().c_str(), c.unknown,
              c.static_cells, c.dynamic, c.other);
  EXPECT_GT(c.unknown, 0u) << path;
  EXPECT_GT(c.static_cells, 0u) << path;
  EXPECT_GT(c.dynamic, 0u) << path;
  EXPECT_EQ(c.other, 0u) << path;
}

// The .3Dscene loads with MRPT: the occupied cells as one coloured point
// cloud (one point per occupied cell, colour by height) and the frame axes.
void ExpectScene(const std::filesystem::path& path, size_t occupied) {
  mrpt::opengl::COpenGLScene scene;
  ASSERT_TRUE(scene.loadFromFile(path.string())) << path;
  const auto viewport = scene.getViewport("main");
  ASSERT_TRUE(viewport);
  EXPECT_EQ(viewport->size(), 2u);
  const auto cloud = scene.getByClass<mrpt::opengl::CPointCloudColoured>();
  ASSERT_TRUE(cloud);
  EXPECT_EQ(cloud->size(), occupied);
  for (size_t i = 0; i < cloud->size(); ++i) {
    const auto q = cloud->getPoint3Df(i);
    float r = 0, g = 0, b = 0;
    cloud->getPointColor_fast(i, r, g, b);
    const float h = std::clamp(q.z / 2.5f, 0.0f, 1.0f);
    ASSERT_NEAR(r, h, 0.01) << "point " << i;
    ASSERT_NEAR(g, 0.3f + 0.4f * (1 - h), 0.01) << "point " << i;
    ASSERT_NEAR(b, 1 - h, 0.01) << "point " << i;
  }
  const auto axes = scene.getByClass<mrpt::opengl::CSetOfObjects>();
  ASSERT_TRUE(axes);
  EXPECT_GT(axes->size(), 0u);
}

class TemporalCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    const auto fast = dir_->path() / "fast.ini";
    std::ofstream(fast) << "[sim_panorama]\nwidth = 64\nheight = 16\n\n[sim_record]\npatrol_period_min = 120\n";
    const std::string world = Q(SourceDir() / "ini/worlds/office.ini");
    record_ok_ =
        EvermapWithoutLeakCheck("--quiet sim record --world " + world + " --scenario patrol --start 2026-11-02T00:00 --days 2 --ini " +
                Q(fast) + " -o " + Q(Path("train.rawlog")))
                .exit_code == 0 &&
        EvermapWithoutLeakCheck("--quiet sim record --world " + world + " --scenario patrol --start 2026-11-04T00:00 --days 1 --ini " +
                Q(fast) + " -o " + Q(Path("test.rawlog")))
                .exit_code == 0;
    build_ = new CommandResult(EvermapWithoutLeakCheck("--quiet temporal build --rawlog " + Q(Path("train.rawlog")) + " --places " +
                                       Ini("places.ini") + " --ini " + Ini("temporal.ini") + " -o " +
                                       Q(Path("office.evtm"))));
  }
  static void TearDownTestSuite() {
    delete build_;
    delete dir_;
  }
  static std::filesystem::path Path(const std::string& name) { return dir_->path() / name; }

  static TempDir* dir_;
  static bool record_ok_;
  static CommandResult* build_;
};
TempDir* TemporalCli::dir_ = nullptr;
bool TemporalCli::record_ok_ = false;
CommandResult* TemporalCli::build_ = nullptr;

TEST_F(TemporalCli, BuildInfoPredictLocalise) {
  ASSERT_TRUE(record_ok_);
  ASSERT_EQ(build_->exit_code, 0) << build_->err;
  EXPECT_NE(build_->out.find("from 192 of 192 range frames"), std::string::npos) << build_->out;
  EXPECT_NE(build_->out.find("resolution 0.25 m"), std::string::npos) << build_->out;

  const auto info = EvermapWithoutLeakCheck("temporal info --map " + Q(Path("office.evtm")));
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("8 places"), std::string::npos) << info.out;
  for (const char* place : {"kitchen", "meeting", "desk_north", "desk_south", "printer", "entrance", "shelves", "sofa"}) {
    EXPECT_NE(info.out.find(std::string("  ") + place + ": "), std::string::npos) << place;
  }

  const auto predict = EvermapWithoutLeakCheck("temporal predict --map " + Q(Path("office.evtm")) +
                               " --place meeting --at 2026-11-05T10:00 -o " + Q(Path("m.bt")) + " --png " +
                               Q(Path("m.png")) + " --3dscene " + Q(Path("m.3Dscene")) + " --dynamics " +
                               Q(Path("md.png")));
  ASSERT_EQ(predict.exit_code, 0) << predict.err;
  const auto bt = ReadBytes(Path("m.bt"));
  const std::string head(bt.begin(), bt.begin() + std::min<size_t>(bt.size(), 26));
  EXPECT_EQ(head, "# Octomap OcTree binary fi");
  // "meeting at <time> (order k): <occupied> occupied, <free> free of <n> cells"
  const long long occupied = NumberAfter(predict.out, "): ");
  const long long free_cells = NumberAfter(predict.out, " occupied, ");
  const long long cells = NumberAfter(predict.out, " free of ");
  ASSERT_GT(occupied, 0) << predict.out;
  ASSERT_GT(free_cells, 0) << predict.out;
  EXPECT_EQ(occupied + free_cells, cells) << predict.out;
  ExpectSlicePng(Path("m.png"));
  ExpectDynamicsPng(Path("md.png"), Path("m.png"));
  ExpectScene(Path("m.3Dscene"), static_cast<size_t>(occupied));

  const auto loc = EvermapWithoutLeakCheck("--quiet temporal localise --map " + Q(Path("office.evtm")) + " --rawlog " +
                           Q(Path("test.rawlog")) + " --ini " + Ini("temporal.ini") + " --order 0..4 --csv " +
                           Q(Path("loc.csv")));
  ASSERT_EQ(loc.exit_code, 0) << loc.err;
  // One error-rate line per order; the occupancy of a place tells it apart
  // from the others for most frames even after two days of training.
  for (int order = 0; order <= 4; ++order) {
    const std::string key = "order " + std::to_string(order) + ": ";
    const size_t at = loc.out.rfind(key);
    ASSERT_NE(at, std::string::npos) << loc.out;
    int wrong = -1, total = -1;
    ASSERT_EQ(std::sscanf(loc.out.c_str() + at + key.size(), "%d/%d", &wrong, &total), 2) << loc.out;
    EXPECT_EQ(total, 96);
    EXPECT_LE(wrong, 24) << "order " << order;  // at most 25 % wrong
  }
  std::ifstream csv(Path("loc.csv"));
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("stamp,order,truth,chosen,correct,d_kitchen,", 0), 0u) << header;
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 96 * 5);
}

TEST_F(TemporalCli, BadInputIsAClearError) {
  ASSERT_EQ(build_->exit_code, 0) << build_->err;
  const auto place = EvermapWithoutLeakCheck("temporal predict --map " + Q(Path("office.evtm")) +
                             " --place nowhere --at 2026-11-05T10:00 -o " + Q(Path("x.bt")));
  EXPECT_EQ(place.exit_code, 2);
  EXPECT_NE(place.err.find("places: kitchen, meeting"), std::string::npos) << place.err;
  EXPECT_FALSE(std::filesystem::exists(Path("x.bt")));

  auto bytes = ReadBytes(Path("office.evtm"));
  bytes.resize(bytes.size() / 2);
  WriteBytes(Path("cut.evtm"), bytes);
  const auto cut = EvermapWithoutLeakCheck("temporal info --map " + Q(Path("cut.evtm")));
  EXPECT_EQ(cut.exit_code, 1);
  EXPECT_NE(cut.err.find("cut.evtm"), std::string::npos) << cut.err;

  std::ofstream(Path("bad.ini")) << "[temporal_octree]\nresolution = 1\n";
  const auto ini = EvermapWithoutLeakCheck("temporal build --rawlog " + Q(Path("train.rawlog")) + " --places " + Ini("places.ini") +
                           " --ini " + Q(Path("bad.ini")) + " -o " + Q(Path("z.evtm")));
  EXPECT_EQ(ini.exit_code, 1);
  EXPECT_NE(ini.err.find("resolution"), std::string::npos) << ini.err;
  EXPECT_NE(ini.err.find("unknown key"), std::string::npos) << ini.err;

  const auto missing = EvermapWithoutLeakCheck("temporal build --rawlog " + Q(Path("nope.rawlog")) + " --places " +
                               Ini("places.ini") + " -o " + Q(Path("z.evtm")));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("nope.rawlog"), std::string::npos) << missing.err;
  EXPECT_FALSE(std::filesystem::exists(Path("z.evtm")));
}

}  // namespace
}  // namespace evermap::testing
