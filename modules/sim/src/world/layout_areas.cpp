// Kitchen (north-west), lounge with printer (south-west), meeting area
// (north-east), bookshelves (east wall), storeroom contents (south-east), the
// book island in the middle and the plants. Anchored to the walls they stand
// against, so a larger floor keeps every area intact.
#include <numbers>
#include <string>

#include "world/layout.h"

namespace evermap::sim::world {

namespace {

constexpr double kPi = std::numbers::pi;

std::uint32_t Id(LayoutBuilder& b, const std::string& name, Kind kind = Kind::kStatic,
                 int index = 0) {
  return b.registry().Add(name, kind, index);
}

void AddBox(LayoutBuilder& b, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Texture t,
            float r, float g, float bl, float scale, std::uint32_t id) {
  b.Add(AxisBox(lo, hi, Mat(t, r, g, bl, b.NextSeed(), scale), id));
}

void BuildKitchen(const WorldOptions& w, LayoutBuilder& b) {
  const double Y = w.floor_y_m;
  const std::uint32_t counter = Id(b, "kitchen_counter");
  AddBox(b, {1.5, Y - 0.7, 0}, {4.5, Y - 0.1, 0.86}, Texture::kWood, 0.82f, 0.8f, 0.74f, 0.08f,
         counter);
  AddBox(b, {1.5, Y - 0.72, 0.86}, {4.5, Y - 0.1, 0.9}, Texture::kCarpet, 0.25f, 0.25f, 0.27f,
         0.05f, counter);
  AddBox(b, {1.95, Y - 0.6, 0.9}, {2.45, Y - 0.2, 0.91}, Texture::kMetal, 0.7f, 0.7f, 0.72f, 0.05f,
         counter);
  AddBox(b, {1.5, Y - 0.12, 0.9}, {4.5, Y - 0.1, 1.45}, Texture::kCeiling, 0.9f, 0.9f, 0.93f, 0.15f,
         counter);
  AddBox(b, {1.5, Y - 0.45, 1.45}, {4.5, Y - 0.1, 2.15}, Texture::kWood, 0.8f, 0.78f, 0.72f, 0.08f,
         Id(b, "kitchen_cabinets"));
  AddBox(b, {4.6, Y - 0.75, 0}, {5.3, Y - 0.1, 1.85}, Texture::kMetal, 0.82f, 0.82f, 0.84f, 0.1f,
         Id(b, "fridge"));
  const std::uint32_t microwave = Id(b, "microwave");
  AddBox(b, {3.55, Y - 0.58, 0.9}, {4.05, Y - 0.22, 1.2}, Texture::kMetal, 0.3f, 0.3f, 0.32f, 0.05f,
         microwave);
  AddBox(b, {3.6, Y - 0.59, 0.95}, {3.9, Y - 0.58, 1.15}, Texture::kScreen, 0.1f, 0.1f, 0.1f, 0.1f,
         microwave);
  AddBox(b, {2.85, Y - 0.5, 0.9}, {3.15, Y - 0.2, 1.26}, Texture::kMetal, 0.15f, 0.15f, 0.16f,
         0.05f, Id(b, "coffee_machine"));
  const std::uint32_t table = Id(b, "kitchen_table");
  AddBox(b, {2.1, Y - 3.4, 0.72}, {3.1, Y - 2.6, 0.75}, Texture::kWood, 0.7f, 0.55f, 0.38f, 0.05f,
         table);
  AddBox(b, {2.55, Y - 3.05, 0}, {2.65, Y - 2.95, 0.72}, Texture::kMetal, 0.4f, 0.4f, 0.42f, 0.05f,
         table);
  for (int k = 0; k < 2; ++k) {
    const double x = 2.3 + 0.6 * k;
    const std::uint32_t stool = Id(b, "kitchen_stool_" + std::to_string(k + 1));
    AddBox(b, {x - 0.18, Y - 3.88, 0.6}, {x + 0.18, Y - 3.52, 0.65}, Texture::kFabric, 0.6f, 0.2f,
           0.15f, 0.02f, stool);
    AddBox(b, {x - 0.03, Y - 3.73, 0}, {x + 0.03, Y - 3.67, 0.6}, Texture::kMetal, 0.5f, 0.5f,
           0.52f, 0.05f, stool);
  }
}

void BuildLounge(LayoutBuilder& b) {
  const std::uint32_t sofa = Id(b, "sofa");
  AddBox(b, {1.3, 2.0, 0}, {2.15, 3.8, 0.45}, Texture::kFabric, 0.25f, 0.3f, 0.5f, 0.02f, sofa);
  AddBox(b, {1.3, 2.0, 0.45}, {1.52, 3.8, 0.88}, Texture::kFabric, 0.25f, 0.3f, 0.5f, 0.02f, sofa);
  AddBox(b, {1.52, 2.0, 0.45}, {2.15, 2.16, 0.62}, Texture::kFabric, 0.22f, 0.27f, 0.45f, 0.02f,
         sofa);
  AddBox(b, {1.52, 3.64, 0.45}, {2.15, 3.8, 0.62}, Texture::kFabric, 0.22f, 0.27f, 0.45f, 0.02f,
         sofa);
  AddBox(b, {1.55, 2.5, 0.45}, {1.75, 2.85, 0.75}, Texture::kFabric, 0.7f, 0.55f, 0.2f, 0.02f,
         sofa);
  const std::uint32_t table = Id(b, "coffee_table");
  AddBox(b, {2.55, 2.6, 0.42}, {3.45, 3.2, 0.45}, Texture::kWood, 0.5f, 0.35f, 0.22f, 0.05f, table);
  AddBox(b, {2.65, 2.7, 0}, {3.35, 3.1, 0.42}, Texture::kWood, 0.45f, 0.32f, 0.2f, 0.05f, table);
  AddBox(b, {2.9, 2.7, 0.45}, {3.2, 3.0, 0.46}, Texture::kPoster, 0.8f, 0.7f, 0.5f, 0.05f, table);
  AddShelf(b, {2.8, 0.1, 0.0}, 1.6, 0.35, 2.0, 5, Mat(Texture::kWood, 0.55f, 0.4f, 0.28f, 0, 0.05f),
           Texture::kBooks, Id(b, "shelf_1"));
  const std::uint32_t printer = Id(b, "printer");
  AddBox(b, {4.45, 0.15, 0}, {5.15, 0.75, 1.0}, Texture::kMetal, 0.85f, 0.85f, 0.83f, 0.05f,
         printer);
  AddBox(b, {4.65, 0.55, 1.0}, {4.95, 0.72, 1.04}, Texture::kScreen, 0.1f, 0.12f, 0.15f, 0.05f,
         printer);
  AddBox(b, {4.55, 0.2, 1.0}, {5.0, 0.5, 1.03}, Texture::kPoster, 0.95f, 0.95f, 0.95f, 0.05f,
         printer);
}

void BuildMeeting(const WorldOptions& w, const MeetingOptions& m, LayoutBuilder& b) {
  const double X = w.floor_x_m, Y = w.floor_y_m;
  const Pose2 t{X - 2.8, Y - 2.2, 0.0};
  const std::uint32_t table = Id(b, "meeting_table");
  b.Add(LocalBox(t, {0, 0, 0.725}, {1.2, 0.6, 0.02},
                 Mat(Texture::kWood, 0.45f, 0.3f, 0.2f, b.NextSeed(), 0.06f), table));
  for (double side : {-1.0, 1.0}) {
    b.Add(LocalBox(t, {side * 0.9, 0, 0.355}, {0.04, 0.45, 0.35},
                   Mat(Texture::kMetal, 0.4f, 0.4f, 0.42f, b.NextSeed()), table));
  }
  Layout& L = b.layout();
  const Pose2 seats[8] = {{-0.8, -1.05, kPi / 2}, {0.8, -1.05, kPi / 2}, {-0.8, 1.05, -kPi / 2},
                          {0.8, 1.05, -kPi / 2},  {0.0, -1.1, kPi / 2},  {0.0, 1.1, -kPi / 2},
                          {-1.75, 0.0, 0.0},      {1.75, 0.0, kPi}};
  for (int k = 0; k < 4 + m.extra_chairs; ++k) {
    const Pose2 seat = t.Compose(seats[k]);
    L.meeting_seats.push_back(seat);
    if (k < 4) {
      AddChair(L.static_boxes, seat, b.NextSeed(), Id(b, "meeting_seat_" + std::to_string(k + 1)));
    } else {
      L.meeting_chair_ids.push_back(
          Id(b, "meeting_chair_" + std::to_string(k - 3), Kind::kMeetingChair, k - 4));
    }
  }
  AddBox(b, {X - 0.16, t.y - 0.6, 1.1}, {X - 0.1, t.y + 0.6, 1.8}, Texture::kScreen, 0.08f, 0.08f,
         0.1f, 0.1f, Id(b, "tv"));
  AddBox(b, {t.x - 1.1, Y - 0.13, 0.95}, {t.x + 1.1, Y - 0.1, 2.05}, Texture::kPoster, 0.93f, 0.93f,
         0.9f, 0.15f, Id(b, "whiteboard"));
}

}  // namespace

void BuildAreas(const WorldOptions& w, const MeetingOptions& m, LayoutBuilder& b) {
  const double X = w.floor_x_m, Y = w.floor_y_m;
  BuildKitchen(w, b);
  BuildLounge(b);
  BuildMeeting(w, m, b);
  const Material wood = Mat(Texture::kWood, 0.55f, 0.4f, 0.28f, 0, 0.05f);
  AddShelf(b, {X - 0.1, 4.6, kPi / 2}, 1.1, 0.38, 2.0, 5, wood, Texture::kBooks, Id(b, "shelf_2"));
  AddShelf(b, {X - 0.1, 5.8, kPi / 2}, 1.1, 0.38, 2.0, 5, wood, Texture::kBooks, Id(b, "shelf_3"));
  const Material metal = Mat(Texture::kMetal, 0.6f, 0.6f, 0.62f, 0, 0.05f);
  AddShelf(b, {X - 1.55, 0.1, 0.0}, 2.6, 0.45, 2.1, 4, metal, Texture::kCardboard,
           Id(b, "shelf_4"));
  AddBox(b, {X - 2.8, 2.35, 0}, {X - 2.2, 2.85, 0.5}, Texture::kCardboard, 0.7f, 0.55f, 0.35f, 0.2f,
         Id(b, "storeroom_boxes"));
  // The island: two low bookshelves back to back in the middle of the
  // office, with planters on top; the route loops around it.
  const std::uint32_t island = Id(b, "island");
  AddShelf(b, {X / 2, Y / 2, 0.0}, 3.0, 0.3, 1.1, 3, wood, Texture::kBooks, island);
  AddShelf(b, {X / 2, Y / 2, kPi}, 3.0, 0.3, 1.1, 3, wood, Texture::kBooks, island);
  for (int k = -1; k <= 1; ++k) {
    AddBox(b, {X / 2 + k * 1.0 - 0.3, Y / 2 - 0.18, 1.1},
           {X / 2 + k * 1.0 + 0.3, Y / 2 + 0.18, 1.38}, Texture::kFoliage, 0.25f, 0.5f, 0.22f,
           0.05f, island);
  }
  Layout& L = b.layout();
  L.plant_xy = {X / 2 + 2.35, Y / 2};
  L.plant_id = Id(b, "plant_1", Kind::kPlant);
  AddPlant(L.static_boxes, {1.65, Y - 4.0}, 1.2, b.NextSeed(), Id(b, "plant_2"));
  AddPlant(L.static_boxes, {1.7, 1.5}, 1.0, b.NextSeed(), Id(b, "plant_3"));
  AddPlant(L.static_boxes, {X - 0.45, Y - 4.7}, 1.4, b.NextSeed(), Id(b, "plant_4"));
  L.cart_id = Id(b, "cleaning_cart", Kind::kCart);
  L.delivery_id = Id(b, "box_delivery", Kind::kDelivery);
}

Layout BuildLayout(const WorldConfig& config, ObjectRegistry& registry) {
  Layout layout;
  LayoutBuilder b(config.world.seed, layout, registry);
  BuildStructure(config.world, b);
  BuildDesks(config.world, config.people, b);
  BuildAreas(config.world, config.meeting, b);
  return layout;
}

}  // namespace evermap::sim::world
