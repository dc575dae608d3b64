// `evermap sim record --images external --image-format jpg --gzip 1`: the
// images beside the rawlog in <stem>_Images as rawlog-grabber stores them,
// read by MRPT's rawlog-edit (which finds the folder and loads every image
// with --de-externalize) and by evermap's pipelines, which build the same
// places map from it as from the embedded recording; an existing recording
// is never replaced.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "cli.h"
#include "process.h"

namespace evermap::testing {
namespace {

namespace fs = std::filesystem;

std::string Q(const fs::path& p) { return ShellQuote(p.string()); }

// Two rounds of the 8 places (16 visits), small panoramas.
fs::path ShortPatrolIni(const TempDir& dir) {
  const fs::path path = dir.path() / "sim.ini";
  std::ofstream(path) << "[sim_panorama]\nwidth = 64\nheight = 16\n\n[sim_record]\npatrol_period_min = 720\n";
  return path;
}

std::string Record(const TempDir& dir, const fs::path& rawlog, const std::string& flags) {
  return "sim record --world " + Q(SourceDir() / "ini/worlds/office.ini") +
         " --scenario patrol --start 2026-11-03T00:00 --ini " + Q(ShortPatrolIni(dir)) + " " + flags + " -o " +
         Q(rawlog);
}

size_t FilesIn(const fs::path& dir) {
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.is_regular_file();
  return n;
}

TEST(SimRecordImagesCli, ExternalImagesAreReadByRawlogEditAndEvermap) {
  TempDir dir;
  const fs::path rawlog = dir.path() / "patrol.rawlog";
  const auto r = Evermap(Record(dir, rawlog, "--images external --image-format jpg --gzip 1 --json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const fs::path images = dir.path() / "patrol_Images";
  EXPECT_EQ(j["images_dir"], images.string());
  EXPECT_EQ(j["image_files"], 32);  // a panorama and an RGB-D intensity image per visit
  ASSERT_TRUE(fs::is_directory(images));
  EXPECT_EQ(FilesIn(images), 32u);
  EXPECT_TRUE(fs::exists(images / "img_PANO_1793664000.000000000.jpg"));
  EXPECT_TRUE(fs::exists(images / "3DCAM_RGBD_1793664000.000000000_INT.jpg"));
  std::ifstream in(rawlog, std::ios::binary);
  EXPECT_EQ(in.get(), 0x1f);  // gzip
  EXPECT_EQ(in.get(), 0x8b);

  const auto info = Evermap("rawlog info --json " + Q(rawlog));
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const auto ij = nlohmann::json::parse(info.out);
  EXPECT_EQ(ij["status"], "clean");
  EXPECT_EQ(ij["entries"], 16 * 6);

  // The places map built from it equals the one built from the embedded
  // recording of the same patrol (the JPEG files hold the embedded bytes).
  const fs::path embedded = dir.path() / "embedded.rawlog";
  ASSERT_EQ(Evermap(Record(dir, embedded, "")).exit_code, 0);
  for (const auto& [input, map] : {std::pair{rawlog, dir.path() / "external.evpl"},
                                   std::pair{embedded, dir.path() / "embedded.evpl"}}) {
    const auto build = EvermapWithoutLeakCheck("--quiet places build --rawlog " + Q(input) + " --places " +
                                               Q(SourceDir() / "ini/places.ini") + " --ini " +
                                               Q(SourceDir() / "ini/places_features.ini") + " -o " + Q(map));
    ASSERT_EQ(build.exit_code, 0) << build.err;
  }
  EXPECT_EQ(ReadBytes(dir.path() / "external.evpl"), ReadBytes(dir.path() / "embedded.evpl"));

  if (!fs::exists("/usr/bin/rawlog-edit")) GTEST_SKIP() << "MRPT's rawlog-edit is not installed";
  const auto edit = RunCommand("cd " + Q(dir.path()) + " && /usr/bin/rawlog-edit --info -i patrol.rawlog");
  ASSERT_EQ(edit.exit_code, 0) << edit.err;
  EXPECT_NE(edit.out.find("Found external storage directory: patrol_Images"), std::string::npos) << edit.out;
  EXPECT_NE(edit.out.find("Overall number of objects         : 96"), std::string::npos) << edit.out;
  // --de-externalize loads every image file (a missing one is an error).
  const auto load = RunCommand("/usr/bin/rawlog-edit --de-externalize -i " + Q(rawlog) + " -o " +
                               Q(dir.path() / "inlined.rawlog"));
  ASSERT_EQ(load.exit_code, 0) << load.err;
  EXPECT_NE(load.out.find("Entries converted                 : 32"), std::string::npos) << load.out;
}

TEST(SimRecordImagesCli, NeverReplacesARecordingAndRefusesMisplacedFlags) {
  TempDir dir;
  const fs::path rawlog = dir.path() / "p.rawlog";
  ASSERT_EQ(Evermap("--quiet " + Record(dir, rawlog, "--images external")).exit_code, 0);
  const auto before = ReadBytes(rawlog);
  ASSERT_EQ(FilesIn(dir.path() / "p_Images"), 32u);
  EXPECT_TRUE(fs::exists(dir.path() / "p_Images" / "img_PANO_1793664000.000000000.png"));  // png by default

  const auto again = Evermap("--quiet " + Record(dir, rawlog, "--images external"));
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find(rawlog.string() + ": exists"), std::string::npos) << again.err;
  EXPECT_EQ(ReadBytes(rawlog), before);
  EXPECT_EQ(FilesIn(dir.path() / "p_Images"), 32u);

  // An images folder of someone else's is never mixed into.
  fs::create_directory(dir.path() / "q_Images");
  std::ofstream(dir.path() / "q_Images" / "mine.txt") << "keep";
  const auto mixed = Evermap("--quiet " + Record(dir, dir.path() / "q.rawlog", "--images external"));
  EXPECT_EQ(mixed.exit_code, 2);
  EXPECT_NE(mixed.err.find((dir.path() / "q_Images").string()), std::string::npos) << mixed.err;
  EXPECT_FALSE(fs::exists(dir.path() / "q.rawlog"));
  EXPECT_EQ(FilesIn(dir.path() / "q_Images"), 1u);

  const auto misplaced = Evermap(Record(dir, dir.path() / "r.rawlog", "--image-format jpg"));
  EXPECT_EQ(misplaced.exit_code, 2);
  EXPECT_NE(misplaced.err.find("--images external"), std::string::npos) << misplaced.err;
  const auto level = Evermap(Record(dir, dir.path() / "r.rawlog", "--gzip 10"));
  EXPECT_EQ(level.exit_code, 2);
  // Nothing was left behind by the refused runs (no temporary files or folders).
  size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) entries += e.path().filename() != "sim.ini";
  EXPECT_EQ(entries, 3u) << "p.rawlog, p_Images, q_Images";
}

// SIGTERM while images are being written: the temporary rawlog and the
// temporary images folder go, with every image in it; nothing else appears.
TEST(SimRecordImagesCli, InterruptedRecordingLeavesNothing) {
  TempDir dir;
  const fs::path rawlog = dir.path() / "long.rawlog";
  EvermapProcess record({"sim", "record", "--world", (SourceDir() / "ini/worlds/office.ini").string(), "--scenario",
                         "patrol", "--start", "2026-11-02T00:00", "--days", "365", "--images", "external", "-o",
                         rawlog.string()},
                        dir.path() / "out", dir.path() / "err");
  // Wait until images are being written into the temporary folder.
  auto images_written = [&] {
    for (const auto& e : fs::directory_iterator(dir.path())) {
      if (e.is_directory() && e.path().filename().string().rfind("long_Images.tmp.", 0) == 0 &&
          fs::directory_iterator(e.path()) != fs::directory_iterator{}) {
        return true;
      }
    }
    return false;
  };
  while (record.Running() && !images_written()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(record.Running()) << "ended before it could be interrupted: " << record.Err();
  record.Signal(SIGTERM);
  EXPECT_EQ(record.Wait(), 128 + SIGTERM) << record.Err();
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir.path())) {
    const std::string name = e.path().filename().string();
    if (name != "out" && name != "err") left.push_back(name);
  }
  EXPECT_TRUE(left.empty()) << left.front();
}

}  // namespace
}  // namespace evermap::testing
