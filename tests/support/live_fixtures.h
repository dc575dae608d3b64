// rawlog-grabber INIs, recordings and outputs for the tests of live inputs
// (io/live_source.h, `evermap live`, `--live`, `navigate --live`): MRPT's
// CCameraSensor replaying a rawlog (grabber_type = rawlog), a folder of
// images (image_dir) or a video (ffmpeg) stands in for a camera, so no
// hardware is needed. Header only.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "test_files.h"

namespace evermap::testing {

// The *.rawlog files directly in `dir` (a recording is named by the time it
// started, so tests find it this way), sorted by name (= by start time).
inline std::vector<std::filesystem::path> RawlogsIn(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> out;
  if (!std::filesystem::is_directory(dir)) return out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() == ".rawlog") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// "[global]" of a grabber INI recording to <prefix>_<date>.rawlog, sensors
// launched at once.
inline std::string GrabberGlobal(const std::filesystem::path& prefix) {
  return "[global]\nrawlog_prefix = " + prefix.string() + "\ntime_between_launches = 0\n\n";
}

// A CCameraSensor section replaying the CObservationImage labelled `label`
// of `rawlog`, with their stamps, `rate_hz` images a second; it ends
// ("Reached end of rawlog") after the last one.
inline std::string RawlogCameraSection(const std::string& section,
                                       const std::filesystem::path& rawlog,
                                       const std::string& label, double rate_hz) {
  return "[" + section + "]\ndriver = CCameraSensor\nprocess_rate = " + std::to_string(rate_hz) +
         "\nsensorLabel = " + label + "\ngrabber_type = rawlog\nrawlog_file = " + rawlog.string() +
         "\nrawlog_camera_sensor_label = " + label + "\n";
}

// A CCameraSensor section reading `dir`/img_0000.png ... img_<n-1>.png
// (grabber_type = image_dir; MRPT 2.5.8 reads `left_format`), `rate_hz`
// images a second; it ends ("Reached end index.") after the last one.
inline std::string ImageDirCameraSection(const std::string& section, const std::string& label,
                                         const std::filesystem::path& dir, int n, double rate_hz) {
  return "[" + section + "]\ndriver = CCameraSensor\nprocess_rate = " + std::to_string(rate_hz) +
         "\nsensorLabel = " + label +
         "\ngrabber_type = image_dir\nimage_dir_url = " + dir.string() +
         "\nleft_format = img_%04d.png\nstart_index = 0\nend_index = " + std::to_string(n - 1) +
         "\n";
}

// Writes `text` to `path` (creating its directory) and returns the path.
inline std::filesystem::path WriteTextFile(const std::filesystem::path& path,
                                           const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << text;
  return path;
}

// A grabber INI at `ini` recording to <prefix>_<date>.rawlog with one
// CCameraSensor (section PANO_CAMERA, label PANO) replaying the PANO images of
// `rawlog`.
inline void WriteRawlogCameraIni(const std::filesystem::path& ini,
                                 const std::filesystem::path& prefix,
                                 const std::filesystem::path& rawlog, double rate_hz) {
  WriteTextFile(
      ini, GrabberGlobal(prefix) + RawlogCameraSection("PANO_CAMERA", rawlog, "PANO", rate_hz));
}

// One JSON object per non-empty line (--json-lines output).
inline std::vector<nlohmann::json> JsonLines(const std::filesystem::path& path) {
  std::vector<nlohmann::json> out;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  }
  return out;
}

// Complete lines so far (the file is being written).
inline size_t CountLines(const std::filesystem::path& path) {
  std::ifstream in(path);
  return static_cast<size_t>(
      std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n'));
}

// Every file under `dir` (relative path -> bytes; directories with no
// bytes), to check that a map bundle did not change at all.
inline std::map<std::string, std::vector<uint8_t>> TreeBytes(const std::filesystem::path& dir) {
  std::map<std::string, std::vector<uint8_t>> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    const std::string rel = std::filesystem::relative(e.path(), dir).string();
    out[rel] = e.is_regular_file() ? ReadBytes(e.path()) : std::vector<uint8_t>{};
  }
  return out;
}

}  // namespace evermap::testing
