// Shared helpers of the sim world tests: the shipped world file, edited
// variants of it, and box geometry re-derived independently of src/world.
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "evermap/sim/world.h"
#include "test_files.h"

namespace evermap::sim::testing {

inline std::filesystem::path OfficePath() {
  return evermap::testing::SourceDir() / "ini/worlds/office.ini";
}

inline std::string OfficeText() {
  std::ifstream in(OfficePath());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The shipped text with the line starting with `key =` replaced by `line`
// (or removed if `line` is empty). Fails the test if the key is not there.
inline std::string Edit(const std::string& text, const std::string& key, const std::string& line) {
  std::istringstream in(text);
  std::string out, l;
  bool found = false;
  while (std::getline(in, l)) {
    const bool match = l.rfind(key, 0) == 0 &&
                       (l.size() == key.size() || l[key.size()] == ' ' || l[key.size()] == '=');
    if (!found && match) {
      found = true;
      if (!line.empty()) out += line + "\n";
      continue;
    }
    out += l + "\n";
  }
  EXPECT_TRUE(found) << key;
  return out;
}

// Distance on the floor from p to the footprint of an oriented box.
inline double FootprintDistance(const Box& b, const Eigen::Vector2d& p) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  const Eigen::Vector2d d = p - b.centre.head<2>();
  const double lx = std::abs(c * d.x() + s * d.y()) - b.half_size.x();
  const double ly = std::abs(-s * d.x() + c * d.y()) - b.half_size.y();
  return std::hypot(std::max(0.0, lx), std::max(0.0, ly));
}

// Whether the box reaches into the robot's height band.
inline bool InRobotBand(const Box& b) {
  return b.centre.z() - b.half_size.z() <= 1.5 && b.centre.z() + b.half_size.z() >= 0.05;
}

inline bool SameBox(const Box& a, const Box& b) {
  return a.centre == b.centre && a.half_size == b.half_size && a.yaw == b.yaw &&
         a.object_id == b.object_id && a.material.texture == b.material.texture &&
         a.material.albedo == b.material.albedo && a.material.seed == b.material.seed &&
         a.material.pattern_scale_m == b.material.pattern_scale_m;
}

inline bool SameScene(const Scene& a, const Scene& b) {
  if (a.boxes.size() != b.boxes.size()) return false;
  for (size_t i = 0; i < a.boxes.size(); ++i) {
    if (!SameBox(a.boxes[i], b.boxes[i])) return false;
  }
  return a.lighting.daylight == b.lighting.daylight && a.lighting.lamps == b.lighting.lamps &&
         a.lighting.ambient == b.lighting.ambient &&
         a.lighting.sun_direction == b.lighting.sun_direction &&
         a.lighting.lamp_positions == b.lighting.lamp_positions;
}

// Boxes of one object in a scene.
inline std::vector<Box> BoxesOf(const Scene& s, std::uint32_t id) {
  std::vector<Box> out;
  for (const Box& b : s.boxes) {
    if (b.object_id == id) out.push_back(b);
  }
  return out;
}

inline Eigen::Vector2d MeanXy(const std::vector<Box>& boxes) {
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  for (const Box& b : boxes) m += b.centre.head<2>();
  return boxes.empty() ? m : Eigen::Vector2d(m / static_cast<double>(boxes.size()));
}

}  // namespace evermap::sim::testing
