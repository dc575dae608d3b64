// Floor, ceiling, outer walls with windows, the hallway and storeroom
// partitions with their door openings, ceiling lamps and poster slots.
#include <numbers>
#include <string>

#include "world/layout.h"

namespace evermap::sim::world {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kWall = 0.1;     // wall thickness
constexpr double kDoorTop = 2.1;  // door openings are 1 m x 2.1 m
constexpr double kHallX = 1.2;    // hallway partition x = 1.2 .. 1.3

Material Paint(LayoutBuilder& b) {
  return Mat(Texture::kPaint, 0.86f, 0.84f, 0.79f, b.NextSeed(), 0.4f);
}

void AddWindow(LayoutBuilder& b, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int k) {
  const std::uint32_t id = b.registry().Add("window_" + std::to_string(k));
  b.Add(AxisBox(lo, hi, Mat(Texture::kWindow, 0.7f, 0.8f, 0.9f, b.NextSeed(), 0.5f), id));
}

}  // namespace

void BuildStructure(const WorldOptions& w, LayoutBuilder& b) {
  const double X = w.floor_x_m, Y = w.floor_y_m, H = w.wall_height_m;
  b.Add(AxisBox({0, 0, -0.05}, {X, Y, 0},
                Mat(Texture::kCarpet, 0.33f, 0.36f, 0.40f, b.NextSeed(), 0.5f), 0));
  b.Add(AxisBox({0, 0, H}, {X, Y, H + 0.05},
                Mat(Texture::kCeiling, 0.88f, 0.88f, 0.86f, b.NextSeed(), 0.6f), 0));
  // Outer walls.
  b.Add(AxisBox({0, 0, 0}, {X, kWall, H}, Paint(b), 0));
  b.Add(AxisBox({0, Y - kWall, 0}, {X, Y, H}, Paint(b), 0));
  b.Add(AxisBox({0, kWall, 0}, {kWall, Y - kWall, H}, Paint(b), 0));
  b.Add(AxisBox({X - kWall, kWall, 0}, {X, Y - kWall, H}, Paint(b), 0));

  // Hallway partition with the entrance opening centred on y = Y / 2.
  const double gy0 = Y / 2 - 0.5, gy1 = Y / 2 + 0.5;
  b.Add(AxisBox({kHallX, kWall, 0}, {kHallX + kWall, gy0, H}, Paint(b), 0));
  b.Add(AxisBox({kHallX, gy1, 0}, {kHallX + kWall, Y - kWall, H}, Paint(b), 0));
  b.Add(AxisBox({kHallX, gy0, kDoorTop}, {kHallX + kWall, gy1, H}, Paint(b), 0));
  // The hallway's own wall shows a notice board through the open door.
  b.Add(AxisBox({kWall, Y / 2 - 0.6, 1.0}, {kWall + 0.02, Y / 2 + 0.6, 1.9},
                Mat(Texture::kPoster, 0.75f, 0.6f, 0.45f, b.NextSeed(), 0.2f),
                b.registry().Add("hall_noticeboard")));

  // Storeroom in the south-east corner: x = X-3 .. X, y = 0 .. 3.5, door
  // opening x = X-2.2 .. in its north partition.
  const double sx = X - 3.0, sy = 3.5;
  b.Add(AxisBox({sx - 0.05, kWall, 0}, {sx + 0.05, sy + 0.05, H}, Paint(b), 0));
  b.Add(AxisBox({sx + 0.05, sy - 0.05, 0}, {X - 2.2, sy + 0.05, H}, Paint(b), 0));
  b.Add(AxisBox({X - 1.2, sy - 0.05, 0}, {X - kWall, sy + 0.05, H}, Paint(b), 0));
  b.Add(AxisBox({X - 2.2, sy - 0.05, kDoorTop}, {X - 1.2, sy + 0.05, H}, Paint(b), 0));

  // Doors: the entrance swings into the hallway, the storeroom door into
  // the storeroom, so an open door never stands in the office.
  Layout& L = b.layout();
  L.entrance = {{kHallX + 0.05, gy0 + 0.03},
                kPi / 2,
                kPi,
                0.97,
                b.registry().Add("door_entrance", Kind::kDoor, 0)};
  L.storeroom = {
      {X - 1.23, sy}, kPi, -kPi / 2, 0.97, b.registry().Add("door_storeroom", Kind::kDoor, 1)};

  // Windows: five on the south wall, two on the east wall by the meeting table.
  for (int k = 0; k < 5; ++k) {
    const double cx = 6.0 + 2.4 * k;
    AddWindow(b, {cx - 0.9, kWall, 0.9}, {cx + 0.9, kWall + 0.03, 2.4}, k + 1);
  }
  AddWindow(b, {X - kWall - 0.03, Y - 4.2, 0.9}, {X - kWall, Y - 3.2, 2.4}, 6);
  AddWindow(b, {X - kWall - 0.03, Y - 1.3, 0.9}, {X - kWall, Y - 0.4, 2.4}, 7);

  // Ceiling lamps: a 4 x 3 grid over the office.
  L.lamps_id = b.registry().Add("lamps", Kind::kLamps);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double x = 1.3 + (X - 1.4) * (i + 0.5) / 4, y = Y * (j + 0.5) / 3;
      b.Add(AxisBox({x - 0.3, y - 0.3, H - 0.04}, {x + 0.3, y + 0.3, H},
                    Mat(Texture::kPlain, 0.95f, 0.95f, 0.92f), L.lamps_id));
      L.lamp_positions.emplace_back(x, y, H - 0.06);
    }
  }

  // Poster slots (posters are replaced over time, see drift.h).
  const double z = 1.6;
  const PosterSlot slots[] = {
      {{kHallX + kWall + 0.006, Y / 2 - 2.0, z}, 0.0, 0.3, 0.4, 0},
      {{kHallX + kWall + 0.006, Y / 2 + 2.2, z}, 0.0, 0.3, 0.4, 0},
      {{X / 2 - 1.5, Y - kWall - 0.006, 1.75}, -kPi / 2, 0.35, 0.45, 0},
      {{X / 2 + 1.5, Y - kWall - 0.006, 1.75}, -kPi / 2, 0.35, 0.45, 0},
      {{X - 0.7, sy + 0.056, z}, kPi / 2, 0.25, 0.35, 0},
      {{sx - 0.056, 1.8, z}, kPi, 0.3, 0.4, 0},
  };
  for (PosterSlot s : slots) {
    s.id = b.registry().Add("poster_" + std::to_string(L.posters.size() + 1), Kind::kPoster,
                            static_cast<int>(L.posters.size()));
    L.posters.push_back(s);
  }
}

}  // namespace evermap::sim::world
