// The simulated world at one instant, as the sensors see it: oriented,
// textured boxes plus the lighting. This is the only thing the renderer and
// the range sensors know about the world; schedules, people and events live
// in world.h and produce a Scene for a given time.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace evermap::sim {

// Procedural texture families. Every pattern is a deterministic function of
// (texture, seed, surface coordinates in metres), so a surface looks the
// same from every viewpoint and on every run.
enum class Texture : std::uint8_t {
  kPlain,      // flat albedo
  kPaint,      // wall paint with low-frequency wear and scuffs
  kWood,       // grain stripes (desks, shelves, doors)
  kFabric,     // woven texture (chairs, sofa, clothes)
  kCarpet,     // speckled carpet tiles (floor)
  kCeiling,    // ceiling tile grid
  kBooks,      // vertical book spines of varied width and colour with title marks
  kPoster,     // shapes and glyphs on a background, different for each seed
  kWindow,     // panes and frames; the panes glow with the daylight level
  kMetal,      // brushed grey (cabinets, fridge, chair bases)
  kScreen,     // monitor / laptop screen
  kFoliage,    // leaves (plants)
  kSkin,       // people's heads and hands
  kCardboard,  // parcels and boxes, with tape and labels
};

struct Material {
  Texture texture = Texture::kPlain;
  Eigen::Vector3f albedo{0.5f, 0.5f, 0.5f};  // base colour, linear RGB in [0, 1]
  std::uint32_t seed = 0;                     // pattern seed
  float pattern_scale_m = 0.1f;               // characteristic size of the pattern
};

// An oriented box, the world's only primitive. Its own axes are the world
// axes rotated by `yaw` about z; half_size is along those axes (all > 0).
struct Box {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // world frame, metres
  Eigen::Vector3d half_size = Eigen::Vector3d::Constant(0.5);
  double yaw = 0.0;  // radians, counter-clockwise about +z
  Material material;
  // Ground-truth identity of the object this box belongs to (0 = building
  // structure). Tests and exports use it; algorithms never see it.
  std::uint32_t object_id = 0;
};

struct Lighting {
  float ambient = 0.25f;   // always present (indirect light)
  float daylight = 0.0f;   // 0 (night) .. 1 (bright day) through the windows
  Eigen::Vector3d sun_direction{0.0, -1.0, 0.5};  // towards the light, need not be unit
  float lamps = 0.0f;      // 0 off .. 1 ceiling lamps on
  std::vector<Eigen::Vector3d> lamp_positions;    // world frame, metres
};

struct Scene {
  std::vector<Box> boxes;
  Lighting lighting;
};

}  // namespace evermap::sim
