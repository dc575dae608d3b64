// `evermap experiment episodic` end to end, shortened (1 week, 2 runs per
// robot, 400 features per view): the report, CSV, JSON and plots exist and
// parse, and the CSV's figures agree with the rawlogs it kept.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>

#include <mrpt/obs/CObservationRobotPose.h>

#include "cli.h"
#include "evermap/io/rawlog_source.h"
#include "test_files.h"

namespace evermap::testing {
namespace {

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) out.push_back(cell);
  return out;
}

// Length of the ground-truth path of a rawlog (the simulator's true poses).
double TrueLength(const std::string& rawlog) {
  io::RawlogSource source(rawlog);
  double length = 0.0;
  std::optional<std::pair<double, double>> last;
  source.Run([](const io::SourceItem&) {},
             [&](const io::GroundTruthItem& item) {
               const auto* p = dynamic_cast<const mrpt::obs::CObservationRobotPose*>(item.observation);
               if (!p) return;
               const auto mean = p->pose.getMeanVal();
               if (last) length += std::hypot(mean.x() - last->first, mean.y() - last->second);
               last = {mean.x(), mean.y()};
             });
  return length;
}

TEST(ExperimentCli, ShortEpisodicRunWritesAConsistentReport) {
  const TempDir dir;
  {
    std::ifstream in(SourceDir() / "ini/map.ini");
    std::stringstream text;
    text << in.rdbuf();
    std::string ini = text.str();
    const std::string from = "max_features";
    const size_t at = ini.find(from);
    ASSERT_NE(at, std::string::npos);
    ini.replace(at, ini.find('\n', at) - at, "max_features = 400");
    std::ofstream(dir / "map.ini") << ini;
  }
  const std::string out = (dir / "episodic").string();
  const CommandResult run = EvermapWithoutLeakCheck(
      "experiment episodic --world " + ShellQuote((SourceDir() / "ini/worlds/office.ini").string()) +
      " --start 2026-11-02 --weeks 1 --runs 2 --keep-rawlogs --ini " + ShellQuote((dir / "map.ini").string()) +
      " -o " + ShellQuote(out));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("report: "), std::string::npos) << run.out;

  // summary.json: both robots with the keys.
  std::ifstream summary_file(out + "/summary.json");
  const auto summary = nlohmann::json::parse(summary_file);
  for (const char* robot : {"static", "adaptive"}) {
    const auto& r = summary["robots"][robot];
    for (const char* key : {"runs", "runs_reached_goal", "collisions", "best_view_similarity_mean",
                            "best_view_similarity_std", "path_similarity_mean", "length_mean_m", "length_std_m",
                            "bending_energy_mean", "lateral_mean_m"}) {
      EXPECT_TRUE(r.contains(key)) << robot << " " << key;
    }
    EXPECT_EQ(r["runs"], 2) << "a one-week experiment counts every run";
    EXPECT_GT(r["best_view_similarity_mean"].get<double>(), 50.0);
  }

  // runs.csv: one row per run and robot; lengths agree with the kept rawlogs.
  std::ifstream csv(out + "/runs.csv");
  std::string line;
  std::getline(csv, line);
  const std::vector<std::string> header = Split(line);
  std::map<std::string, size_t> col;
  for (size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
  for (const char* c : {"run", "robot", "start_utc", "length_m", "bending_energy", "lateral_mean_m", "collisions",
                        "avoidance_manoeuvres", "path_similarity_mean", "s_best_0", "ltm_0", "stm_0"}) {
    EXPECT_TRUE(col.contains(c)) << c;
  }
  int rows = 0;
  while (std::getline(csv, line)) {
    const std::vector<std::string> cells = Split(line);
    ASSERT_EQ(cells.size(), header.size()) << line;
    ++rows;
    std::string stamp = cells[col["start_utc"]].substr(0, 16);
    for (char& ch : stamp) {
      if (ch == ':') ch = '-';
    }
    char prefix[16];
    std::snprintf(prefix, sizeof(prefix), "run%02d", std::stoi(cells[col["run"]]));
    const std::string rawlog = out + "/rawlogs/" + prefix + "_" + stamp + "_" + cells[col["robot"]] + ".rawlog";
    ASSERT_TRUE(std::filesystem::exists(rawlog)) << rawlog;
    EXPECT_NEAR(std::stod(cells[col["length_m"]]), TrueLength(rawlog), 0.02 * TrueLength(rawlog)) << rawlog;
  }
  EXPECT_EQ(rows, 4);
  EXPECT_TRUE(std::filesystem::exists(out + "/rawlogs/teach.rawlog"));

  // The plots decode; report.md shows them inline and quotes the paper.
  for (const char* png : {"similarity.png", "length.png", "trajectories.png", "memory.png"}) {
    const cv::Mat image = cv::imread(out + "/" + png);
    EXPECT_FALSE(image.empty()) << png;
    EXPECT_GT(image.cols, 400) << png;
  }
  std::ifstream report_file(out + "/report.md");
  std::stringstream report;
  report << report_file.rdbuf();
  for (const char* text : {"![similarity](similarity.png)", "![trajectories](trajectories.png)", "170.9 ± 84.6",
                           "19.9 ± 0.8", "Results beside the paper"}) {
    EXPECT_NE(report.str().find(text), std::string::npos) << text;
  }
}

TEST(ExperimentCli, BadScheduleIsAUsageError) {
  const TempDir dir;
  const CommandResult tuesday =
      Evermap("experiment episodic --start 2026-11-03 --weeks 1 --runs 2 -o " + ShellQuote((dir / "x").string()));
  EXPECT_EQ(tuesday.exit_code, 2);
  EXPECT_NE(tuesday.err.find("not a Monday"), std::string::npos) << tuesday.err;
  const CommandResult many =
      Evermap("experiment episodic --start 2026-11-02 --weeks 1 --runs 6 -o " + ShellQuote((dir / "x").string()));
  EXPECT_EQ(many.exit_code, 2);
  EXPECT_NE(many.err.find("runs = 6"), std::string::npos) << many.err;
}

}  // namespace
}  // namespace evermap::testing
