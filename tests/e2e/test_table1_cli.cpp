// `evermap experiment table1` end to end on a tiny configuration (one
// training day, a patrol every 4 hours, 48 observations per test day): every
// file of the report is written and consistent with the console summary.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli.h"

namespace evermap::testing {
namespace {

std::string Q(const std::filesystem::path& p) { return ShellQuote(p.string()); }

std::string Slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Table1Cli, WritesTheReport) {
  TempDir dir;
  const auto out = dir.path() / "table1";
  const auto run = EvermapWithoutLeakCheck(
      "--quiet experiment table1 --world " + Q(SourceDir() / "ini/worlds/office.ini") +
      " --days 1 --period 240 --far-days 7 --ini " + Q(SourceDir() / "ini/places_features.ini") + " --temporal-ini " +
      Q(SourceDir() / "ini/temporal.ini") + " -o " + Q(out));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("table1 experiment: 48 training observations over 1 days, test days 2026-11-03 and "
                         "2026-11-10"),
            std::string::npos)
      << run.out;
  for (const char* name : {"report.md", "table1.csv", "summary.json", "error_vs_order.png",
                           "confusion_images_next_day.png", "confusion_images_far_day.png",
                           "confusion_occupancy_next_day.png", "confusion_occupancy_far_day.png"}) {
    EXPECT_TRUE(std::filesystem::exists(out / name)) << name;
  }
  const auto j = nlohmann::json::parse(Slurp(out / "summary.json"));
  EXPECT_EQ(j["training_frames"], 48);
  for (const char* modality : {"images", "occupancy"}) {
    for (const char* horizon : {"next_day", "far_day"}) {
      const auto& h = j[modality][horizon];
      EXPECT_EQ(h["frames"], 48) << modality << " " << horizon;
      ASSERT_EQ(h["orders"].size(), 5u);
      for (const auto& o : h["orders"]) {
        EXPECT_EQ(o["labelled"], 48);
        // The confusion matrix holds every trial, its off-diagonal the errors.
        uint64_t total = 0, wrong = 0;
        for (size_t t = 0; t < o["confusion"].size(); ++t) {
          for (size_t c = 0; c < o["confusion"][t].size(); ++c) {
            total += o["confusion"][t][c].get<uint64_t>();
            if (t != c) wrong += o["confusion"][t][c].get<uint64_t>();
          }
        }
        EXPECT_EQ(total, 48u);
        EXPECT_EQ(wrong, o["errors"].get<uint64_t>());
      }
    }
  }
  const std::string csv = Slurp(out / "table1.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 2 * 5);
  // Every trial: 48 frames x 5 orders, the columns of `temporal localise`,
  // and as many wrong rows as the summary's errors.
  for (const char* modality : {"images", "occupancy"}) {
    for (const char* horizon : {"next_day", "far_day"}) {
      SCOPED_TRACE(std::string(modality) + " " + horizon);
      std::ifstream in(out / ("trials_" + std::string(modality) + "_" + horizon + ".csv"));
      std::string line;
      ASSERT_TRUE(std::getline(in, line));
      EXPECT_EQ(line.rfind("stamp,order,truth,chosen,correct,d_kitchen,", 0), 0u) << line;
      uint64_t rows = 0, wrong = 0;
      while (std::getline(in, line)) {
        std::vector<std::string> fields;
        std::stringstream row(line);
        for (std::string f; std::getline(row, f, ',');) fields.push_back(f);
        ASSERT_EQ(fields.size(), 5u + 8u) << line;  // stamp..correct, a distance per place
        ++rows;
        wrong += fields[4] == "0";
      }
      EXPECT_EQ(rows, 48u * 5);
      uint64_t errors = 0;
      for (const auto& o : j[modality][horizon]["orders"]) errors += o["errors"].get<uint64_t>();
      EXPECT_EQ(wrong, errors);
    }
  }
  const std::string md = Slurp(out / "report.md");
  EXPECT_NE(md.find("| model | order | images, next day | images, 7 days later |"), std::string::npos) << md;
  EXPECT_NE(md.find(" / 35 % |"), std::string::npos);  // the paper's static image figure beside ours

  const auto bad = EvermapWithoutLeakCheck("experiment table1 --period 7 -o " + Q(dir.path() / "x"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("patrol_period_min"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace evermap::testing
