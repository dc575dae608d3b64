// The office's fixed layout, laid out procedurally from the world options and
// the seed: structure (floor, ceiling, walls, windows, partitions, lamps) and
// furniture, plus the spots where the time-varying objects live (desks and
// their chairs, meeting seats, door hinges, poster slots, the growing plant).
//
// Plan (x east, y north, metres; X = floor_x_m, Y = floor_y_m, 20 x 12 as
// shipped): a 1.1 m hallway along the west wall behind a partition at
// x = 1.2..1.3 with the entrance door; kitchen in the north-west, lounge
// (sofa, printer, bookshelf) in the south-west; four rows of desks (two
// back-to-back blocks) along the south windows and the north wall, centred on
// x = X / 2; meeting table in the north-east; bookshelves on the east wall;
// a storeroom in the south-east corner behind a door; a low book island in
// the middle of the open corridor that the route loops around.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "evermap/sim/scene.h"
#include "world/box_builder.h"
#include "world/object_registry.h"
#include "world/world_config.h"

namespace evermap::sim::world {

// Desk frame: origin at the desk centre, +x along the desk, +y towards the
// side where its user sits (the user faces -y).
inline constexpr double kDeskHalfWidth = 0.7;
inline constexpr double kDeskHalfDepth = 0.35;
inline constexpr double kDeskTopZ = 0.74;

struct DeskSpot {
  Pose2 frame;
  std::uint32_t desk_id = 0;
  std::uint32_t chair_id = 0;
  // Person and their belongings; 0 for desks nobody uses.
  std::uint32_t person_id = 0;
  std::uint32_t laptop_id = 0;
  std::uint32_t bag_id = 0;
  std::uint32_t mug_id = 0;
};

// A hinged door leaf: it extends from the hinge along its local +x.
struct DoorSpot {
  Eigen::Vector2d hinge = Eigen::Vector2d::Zero();
  double closed_yaw = 0.0;
  double open_yaw = 0.0;
  double width_m = 1.0;
  std::uint32_t id = 0;
};

// A poster on a wall: centre, yaw of the wall's normal into the room.
struct PosterSlot {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double normal_yaw = 0.0;
  double half_width = 0.3;
  double half_height = 0.4;
  std::uint32_t id = 0;
};

struct Layout {
  std::vector<Box> static_boxes;  // never change
  std::vector<DeskSpot> desks;    // desk k-1 is desk_k
  // Chair frames (+x = the way the sitter faces): 4 fixed seats, then the
  // spots of the extra chairs brought in for the meeting.
  std::vector<Pose2> meeting_seats;
  std::vector<std::uint32_t> meeting_chair_ids;  // the extra chairs
  DoorSpot entrance;
  DoorSpot storeroom;
  std::vector<PosterSlot> posters;
  Eigen::Vector2d plant_xy = Eigen::Vector2d::Zero();  // plant_1, the one that grows
  std::uint32_t plant_id = 0;
  std::uint32_t cart_id = 0;
  std::uint32_t delivery_id = 0;
  std::uint32_t lamps_id = 0;
  std::vector<Eigen::Vector3d> lamp_positions;
};

// Appends boxes and registers objects while the layout is built; gives every
// box its own texture seed.
class LayoutBuilder {
 public:
  LayoutBuilder(std::uint64_t seed, Layout& layout, ObjectRegistry& registry)
      : seed_(seed), layout_(layout), registry_(registry) {}
  std::uint32_t NextSeed();
  double Random(std::int64_t key);  // deterministic in [0, 1)
  Layout& layout() { return layout_; }
  ObjectRegistry& registry() { return registry_; }
  void Add(Box box) { layout_.static_boxes.push_back(box); }

 private:
  std::uint64_t seed_;
  std::uint32_t counter_ = 0;
  Layout& layout_;
  ObjectRegistry& registry_;
};

// The whole layout; registers every object in `registry` in a fixed order.
Layout BuildLayout(const WorldConfig& config, ObjectRegistry& registry);

// Parts (layout_*.cpp).
void BuildStructure(const WorldOptions& w, LayoutBuilder& b);
void BuildDesks(const WorldOptions& w, const PeopleOptions& p, LayoutBuilder& b);
void BuildAreas(const WorldOptions& w, const MeetingOptions& m, LayoutBuilder& b);

// A shelf unit standing at `frame` (+y = its open front), filled with
// `content` (books or cardboard boxes) on each level.
void AddShelf(LayoutBuilder& b, const Pose2& frame, double width, double depth, double height,
              int levels, const Material& frame_material, Texture content, std::uint32_t id);
// A plant: pot plus foliage of the given total height.
void AddPlant(std::vector<Box>& out, const Eigen::Vector2d& xy, double height, std::uint32_t seed,
              std::uint32_t id);
// An office chair in its chair frame (+x = the way the sitter faces).
void AddChair(std::vector<Box>& out, const Pose2& frame, std::uint32_t seed, std::uint32_t id);

}  // namespace evermap::sim::world
