// The Table I report (eval/table1_report.h) from a known result: the
// paper's figures where they belong, the CSV and JSON figures exactly those
// of the result, confusion PNGs of the documented layout; and the options'
// validation.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "evermap/eval/table1_report.h"
#include "evermap/export/confusion_png.h"
#include "test_files.h"

namespace evermap::eval {
namespace {

std::string Slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Two places, orders 0 and 2; image errors only at order 0 on the next day
// (2 of 4 "none"), occupancy one wrong place per order on the far day.
Table1Result KnownResult() {
  Table1Result r;
  r.options.start = ParseIsoUtc("2026-11-02T00:00");
  r.options.train_days = 7;
  r.options.orders = {0, 2};
  r.places = {"kitchen", "sofa"};
  r.test_days = {ParseIsoUtc("2026-11-09T00:00"), ParseIsoUtc("2027-02-08T00:00")};
  r.training_frames = 16;
  r.build = {{"kitchen", 8, 100, 4096, 50, 5}, {"sofa", 8, 120, 5000, 60, 6}};
  for (size_t m = 0; m < 2; ++m) {
    for (size_t h = 0; h < 2; ++h) {
      HorizonResult& hr = r.results[m][h];
      hr.frames = 4;
      hr.per_order = {{0, 4, 0}, {2, 4, 0}};
      hr.confusion.assign(2, {{2, 0, 0}, {0, 2, 0}});
    }
  }
  HorizonResult& img = r.results[kImages][0];
  img.per_order[0].errors = 2;
  img.confusion[0] = {{1, 0, 1}, {0, 1, 1}};
  HorizonResult& occ = r.results[kOccupancy][1];
  occ.per_order[0].errors = 1;
  occ.per_order[1].errors = 1;
  occ.confusion[0] = {{1, 1, 0}, {0, 2, 0}};
  occ.confusion[1] = {{2, 0, 0}, {1, 1, 0}};
  return r;
}

TEST(Table1Report, PaperFigures) {
  EXPECT_EQ(PaperErrorPct(kImages, 0, 0), 35);
  EXPECT_EQ(PaperErrorPct(kImages, 1, 0), 45);
  EXPECT_EQ(PaperErrorPct(kImages, 1, 4), 29);
  EXPECT_EQ(PaperErrorPct(kOccupancy, 0, 4), 7);
  EXPECT_EQ(PaperErrorPct(kOccupancy, 1, 2), 8);
  EXPECT_EQ(PaperErrorPct(kOccupancy, 1, 5), -1);
}

TEST(Table1Report, WritesTheFiguresOfTheResult) {
  evermap::testing::TempDir dir;
  WriteTable1Report(KnownResult(), {"evermap experiment table1 --test", "office"}, dir.path().string());
  const std::string csv = Slurp(dir.path() / "table1.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "modality,horizon,test_day,order,frames,labelled,errors,error_pct,none,paper_error_pct");
  EXPECT_NE(csv.find("images,next_day,2026-11-09,0,4,4,2,50.00,2,35\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("images,next_day,2026-11-09,2,4,4,0,0.00,0,22\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("occupancy,far_day,2027-02-08,2,4,4,1,25.00,0,8\n"), std::string::npos) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 2 * 2);

  const auto j = nlohmann::json::parse(Slurp(dir.path() / "summary.json"));
  EXPECT_EQ(j["world"], "office");
  EXPECT_EQ(j["images"]["next_day"]["orders"][0]["errors"], 2);
  EXPECT_EQ(j["images"]["next_day"]["orders"][0]["none"], 2);
  EXPECT_EQ(j["images"]["next_day"]["best_spectral_order"], 2);
  EXPECT_DOUBLE_EQ(j["images"]["next_day"]["best_over_static"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(j["occupancy"]["far_day"]["best_over_static"].get<double>(), 1.0);
  EXPECT_EQ(j["occupancy"]["far_day"]["orders"][1]["confusion"][1][0], 1);
  EXPECT_EQ(j["build"][1]["features"], 120);

  const std::string md = Slurp(dir.path() / "report.md");
  EXPECT_NE(md.find("| static | - | 50.0 % / 35 % | 0.0 % / 45 % | 0.0 % / 21 % | 25.0 % / 17 % |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| spectral | 2 | 0.0 % / 22 % | 0.0 % / 27 % | 0.0 % / 14 % | 25.0 % / 8 % |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("`evermap experiment table1 --test`"), std::string::npos);

  for (const char* name : {"confusion_images_next_day.png", "confusion_images_far_day.png",
                           "confusion_occupancy_next_day.png", "confusion_occupancy_far_day.png"}) {
    const cv::Mat png = cv::imread((dir.path() / name).string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(png.empty()) << name;
    EXPECT_EQ(png.type(), CV_8UC3);
    // label column + 2 panels of 3 cells of 30 px and a 24 px gap; title and column labels,
    // 2 rows, the error line.
    EXPECT_EQ(png.cols, 104 + 2 * (3 * 30 + 24)) << name;
    EXPECT_EQ(png.rows, 46 + 2 * 30 + 26) << name;
  }
  const cv::Mat plot = cv::imread((dir.path() / "error_vs_order.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(plot.cols, 1000);
  EXPECT_EQ(plot.rows, 560);
}

TEST(Table1Report, ConfusionPngCellsShadeByRowShare) {
  const std::vector<uint8_t> bytes = exporting::RenderConfusionPng({"a", "b"}, {{"static", {{3, 1, 0}, {0, 0, 4}}}});
  const cv::Mat png = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(png.empty());
  auto pixel = [&](int row, int col) { return png.at<cv::Vec3b>(46 + row * 30 + 26, 104 + col * 30 + 26); };
  EXPECT_EQ(pixel(0, 2), cv::Vec3b(255, 255, 255));  // zero: white
  const cv::Vec3b hit = pixel(0, 0), miss = pixel(0, 1), none = pixel(1, 2);
  EXPECT_GT(hit[0], hit[2]);    // diagonal: blue
  EXPECT_GT(miss[2], miss[0]);  // off the diagonal: red
  EXPECT_LT(none[0], miss[0]);  // the whole row: darker than a quarter of it
  EXPECT_THROW(exporting::RenderConfusionPng({"a", "b"}, {{"x", {{1, 0}, {0, 1}}}}), std::invalid_argument);
  EXPECT_THROW(exporting::RenderConfusionPng({"a"}, {}), std::invalid_argument);
}

TEST(Table1Options, Validation) {
  Table1Options o;
  EXPECT_FALSE(o.Validate().has_value());
  o.patrol_period_min = 7;  // does not divide a day
  ASSERT_TRUE(o.Validate().has_value());
  EXPECT_NE(o.Validate()->find("patrol_period_min"), std::string::npos);
  o = Table1Options{};
  o.orders.clear();
  EXPECT_TRUE(o.Validate().has_value());
  o = Table1Options{};
  o.train_days = 0;
  EXPECT_NE(o.Validate()->find("train_days"), std::string::npos);
}

}  // namespace
}  // namespace evermap::eval
