#include "render/shading.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace evermap::sim::render {
namespace {

std::array<std::uint8_t, kSrgbTableSize + 1> MakeSrgbTable() {
  std::array<std::uint8_t, kSrgbTableSize + 1> t{};
  for (int i = 0; i <= kSrgbTableSize; ++i) {
    const double x = static_cast<double>(i) / kSrgbTableSize;
    const double s = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
    t[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(std::lround(std::clamp(s, 0.0, 1.0) * 255.0));
  }
  return t;
}

}  // namespace

const std::array<std::uint8_t, kSrgbTableSize + 1> kSrgbTable = MakeSrgbTable();

std::vector<BoxFrame> Shader::Frames(const Scene& scene) {
  std::vector<BoxFrame> frames;
  frames.reserve(scene.boxes.size());
  for (const Box& b : scene.boxes) frames.emplace_back(b);
  return frames;
}

Shader::Shader(const Scene& scene) : frames_(Frames(scene)), light_(frames_, scene.lighting) {
  materials_.reserve(scene.boxes.size());
  object_ids_.reserve(scene.boxes.size());
  for (const Box& b : scene.boxes) {
    materials_.push_back(b.material);
    object_ids_.push_back(b.object_id);
  }
  const Rgb day(0.85f, 0.92f, 1.0f), night(0.015f, 0.02f, 0.04f);
  pane_colour_ = night + (day - night) * std::clamp(scene.lighting.daylight, 0.0f, 1.0f);
}

}  // namespace evermap::sim::render
