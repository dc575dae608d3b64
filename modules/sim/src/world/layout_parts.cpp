// Reusable furniture pieces: shelf units, plants, office chairs; and the
// LayoutBuilder bookkeeping.
#include <algorithm>

#include "world/hashing.h"
#include "world/layout.h"

namespace evermap::sim::world {

std::uint32_t LayoutBuilder::NextSeed() {
  return static_cast<std::uint32_t>(Hash(seed_, Purpose::kLayout, {counter_++}));
}

double LayoutBuilder::Random(std::int64_t key) {
  return Unit(Hash(seed_, Purpose::kLayout, {-1, key}));
}

void AddShelf(LayoutBuilder& b, const Pose2& frame, double width, double depth, double height,
              int levels, const Material& frame_material, Texture content, std::uint32_t id) {
  auto with_seed = [&b](Material m) {
    m.seed = b.NextSeed();
    return m;
  };
  const double hw = width / 2;
  b.Add(LocalBox(frame, {0, 0.01, height / 2}, {hw, 0.01, height / 2}, with_seed(frame_material),
                 id));
  for (double side : {-1.0, 1.0}) {
    b.Add(LocalBox(frame, {side * (hw - 0.015), depth / 2, height / 2},
                   {0.015, depth / 2, height / 2}, with_seed(frame_material), id));
  }
  const double pitch = (height - 0.07) / levels;
  for (int i = 0; i <= levels; ++i) {
    const double z = 0.05 + i * pitch;
    b.Add(
        LocalBox(frame, {0, depth / 2, z}, {hw, depth / 2, 0.012}, with_seed(frame_material), id));
    if (i == levels) break;
    // Two runs of books (or boxes) per level with a gap of varying place.
    const double inner = width - 0.06;
    const double split = 0.3 + 0.4 * b.Random(b.NextSeed());
    const double gap = 0.04 + 0.12 * b.Random(b.NextSeed());
    const double runs[2][2] = {{-inner / 2, -inner / 2 + inner * split - gap / 2},
                               {-inner / 2 + inner * split + gap / 2, inner / 2}};
    for (const auto& run : runs) {
      const double fill = pitch * (0.65 + 0.25 * b.Random(b.NextSeed()));
      const float shade = static_cast<float>(0.4 + 0.4 * b.Random(b.NextSeed()));
      b.Add(LocalBox(frame, {(run[0] + run[1]) / 2, depth * 0.45, z + 0.012 + fill / 2},
                     {(run[1] - run[0]) / 2, depth * 0.4, fill / 2},
                     Mat(content, shade, 0.8f * shade, 0.6f * shade, b.NextSeed(),
                         content == Texture::kBooks ? 0.03f : 0.15f),
                     id));
    }
  }
}

void AddPlant(std::vector<Box>& out, const Eigen::Vector2d& xy, double height, std::uint32_t seed,
              std::uint32_t id) {
  const Pose2 f{xy.x(), xy.y(), 0.0};
  out.push_back(LocalBox(f, {0, 0, 0.17}, {0.17, 0.17, 0.17},
                         Mat(Texture::kPlain, 0.62f, 0.36f, 0.25f, seed), id));
  // Three leafy layers, each turned against the last.
  const double z0 = 0.3, span = std::max(0.1, height - z0);
  const double halves[3] = {0.24, 0.3, 0.2};
  for (int i = 0; i < 3; ++i) {
    const double lo = z0 + span * i / 3.0, hi = z0 + span * (i + 1) / 3.0;
    out.push_back(LocalBox(f, {0, 0, (lo + hi) / 2},
                           {halves[i], halves[i] * 0.85, (hi - lo) / 2 + 0.02},
                           Mat(Texture::kFoliage, 0.22f, 0.45f, 0.2f, seed + 1 + i, 0.05f), id,
                           0.45 * i + (seed % 7) * 0.1));
  }
}

void AddChair(std::vector<Box>& out, const Pose2& f, std::uint32_t seed, std::uint32_t id) {
  static constexpr float kColours[4][3] = {
      {0.2f, 0.25f, 0.45f}, {0.45f, 0.15f, 0.15f}, {0.2f, 0.2f, 0.22f}, {0.2f, 0.4f, 0.3f}};
  const float* c = kColours[seed % 4];
  const Material fabric = Mat(Texture::kFabric, c[0], c[1], c[2], seed, 0.02f);
  const Material metal = Mat(Texture::kMetal, 0.55f, 0.56f, 0.58f, seed + 1, 0.05f);
  out.push_back(LocalBox(f, {0, 0, 0.04}, {0.3, 0.04, 0.03}, metal, id));
  out.push_back(LocalBox(f, {0, 0, 0.04}, {0.04, 0.3, 0.03}, metal, id));
  out.push_back(LocalBox(f, {0, 0, 0.25}, {0.03, 0.03, 0.19}, metal, id));
  out.push_back(LocalBox(f, {0.02, 0, 0.47}, {0.24, 0.24, 0.04}, fabric, id));
  out.push_back(LocalBox(f, {-0.22, 0, 0.78}, {0.04, 0.22, 0.26}, fabric, id));
}

}  // namespace evermap::sim::world
