// The four rows of desks: two back-to-back blocks, one along the south
// windows and one along the north wall, centred on x = X / 2. Desk k is used
// by person k (k <= [people] count); the rest are free desks. The two blocks
// are laid out point-symmetrically about the floor's centre; what makes each
// desk its own (pedestal side, monitor position, corner item, books) comes
// from the layout seed.
#include <numbers>
#include <string>

#include "world/layout.h"

namespace evermap::sim::world {

namespace {

constexpr double kPi = std::numbers::pi;

// A draw in [0, 1) for desk `number`'s `what`; keyed, not sequential, so
// furnishing a desk leaves every other box's texture seed as it was.
double DeskDraw(LayoutBuilder& b, int number, int what) {
  return b.Random(-1000 - 16 * number - what);
}

std::uint32_t DeskSeed(LayoutBuilder& b, int number, int what) {
  return static_cast<std::uint32_t>(DeskDraw(b, number, what) * 4294967296.0);
}

// The one thing a user keeps in the free back corner beside the monitor (the
// laptop goes in front of it, papers and books on the other side), or nothing.
void AddCornerItem(LayoutBuilder& b, const Pose2& f, int number, std::uint32_t desk) {
  const double top = kDeskTopZ, x = -0.53, y = -0.27;
  const int kind = static_cast<int>(DeskDraw(b, number, 3) * 5);
  auto mat = [&](Texture t, float r, float g, float bl, int what) {
    return Mat(t, r, g, bl, DeskSeed(b, number, what), 0.05f);
  };
  switch (kind) {
    case 1:  // a potted plant
      b.Add(LocalBox(f, {x, y, top + 0.06}, {0.06, 0.06, 0.06},
                     mat(Texture::kPlain, 0.55f, 0.3f, 0.2f, 4), desk));
      b.Add(LocalBox(f, {x, y, top + 0.24}, {0.11, 0.06, 0.12},
                     mat(Texture::kFoliage, 0.2f, 0.45f, 0.2f, 5), desk));
      break;
    case 2:  // upright binders
      b.Add(LocalBox(f, {x, y, top + 0.15}, {0.12, 0.05, 0.15},
                     mat(Texture::kBooks, 0.25f, 0.3f, 0.5f, 4), desk));
      break;
    case 3:  // a desk lamp
      b.Add(LocalBox(f, {x, y, top + 0.01}, {0.07, 0.05, 0.01},
                     mat(Texture::kMetal, 0.2f, 0.2f, 0.22f, 4), desk));
      b.Add(LocalBox(f, {x, y, top + 0.22}, {0.015, 0.015, 0.2},
                     mat(Texture::kMetal, 0.2f, 0.2f, 0.22f, 5), desk));
      b.Add(LocalBox(f, {x + 0.05, y, top + 0.43}, {0.09, 0.05, 0.03},
                     mat(Texture::kPlain, 0.8f, 0.75f, 0.3f, 6), desk));
      break;
    case 4:  // archive boxes, one on the other
      b.Add(LocalBox(f, {x, y, top + 0.1}, {0.12, 0.06, 0.1},
                     mat(Texture::kCardboard, 0.6f, 0.48f, 0.32f, 4), desk));
      b.Add(LocalBox(f, {x, y, top + 0.27}, {0.1, 0.06, 0.07},
                     mat(Texture::kCardboard, 0.62f, 0.5f, 0.34f, 5), desk));
      break;
    default:
      break;
  }
}

// Static desk furniture in the desk frame (+y = the user's side). Each desk's
// pedestal side, monitor position and corner item are drawn from the layout
// seed: desks are alike, but the two blocks are not mirror images.
void AddDesk(LayoutBuilder& b, const Pose2& f, bool divider, int number, std::uint32_t desk,
             std::uint32_t monitor) {
  const Material wood = Mat(Texture::kWood, 0.64f, 0.47f, 0.3f, b.NextSeed(), 0.05f);
  const double hw = kDeskHalfWidth, hd = kDeskHalfDepth, top = kDeskTopZ;
  b.Add(LocalBox(f, {0, 0, top - 0.015}, {hw, hd, 0.015}, wood, desk));
  for (double side : {-1.0, 1.0}) {
    b.Add(LocalBox(f, {side * (hw - 0.03), 0, (top - 0.03) / 2},
                   {0.02, hd - 0.03, (top - 0.03) / 2},
                   Mat(Texture::kWood, 0.6f, 0.45f, 0.3f, b.NextSeed(), 0.05f), desk));
  }
  const double pedestal_x = DeskDraw(b, number, 0) < 0.5 ? -0.42 : 0.42;
  const double monitor_x = 0.16 * (DeskDraw(b, number, 1) - 0.5);
  b.Add(LocalBox(f, {pedestal_x, -0.02, 0.3}, {0.2, 0.25, 0.28},
                 Mat(Texture::kMetal, 0.62f, 0.62f, 0.65f, b.NextSeed(), 0.05f), desk));
  b.Add(LocalBox(f, {0, 0.1, top + 0.01}, {0.22, 0.07, 0.01},
                 Mat(Texture::kPlain, 0.15f, 0.15f, 0.17f), desk));
  // Papers and a pile of books or folders, different on every desk.
  b.Add(LocalBox(f, {0.42, -0.05, top + 0.005}, {0.1, 0.15, 0.005},
                 Mat(Texture::kPoster, 0.9f, 0.9f, 0.88f, b.NextSeed(), 0.05f), desk,
                 0.2 * b.Random(b.NextSeed())));
  if (b.Random(b.NextSeed()) < 0.6) {
    b.Add(LocalBox(f, {0.55, -0.22, top + 0.06}, {0.1, 0.12, 0.06},
                   Mat(Texture::kBooks, 0.5f, 0.3f, 0.3f, b.NextSeed(), 0.03f), desk));
  }
  if (divider) {  // acoustic screen between back-to-back desks
    b.Add(LocalBox(f, {0, -hd, top + 0.22}, {hw, 0.015, 0.22},
                   Mat(Texture::kFabric, 0.3f, 0.45f, 0.55f, b.NextSeed(), 0.03f), desk));
  }
  b.Add(LocalBox(f, {monitor_x, -0.18, top + 0.32}, {0.28, 0.015, 0.17},
                 Mat(Texture::kScreen, 0.1f, 0.1f, 0.12f, b.NextSeed()), monitor));
  b.Add(LocalBox(f, {monitor_x, -0.2, top + 0.08}, {0.035, 0.025, 0.08},
                 Mat(Texture::kMetal, 0.3f, 0.3f, 0.32f, b.NextSeed()), monitor));
  b.Add(LocalBox(f, {monitor_x, -0.2, top + 0.005}, {0.1, 0.08, 0.005},
                 Mat(Texture::kMetal, 0.3f, 0.3f, 0.32f, b.NextSeed()), monitor));
  AddCornerItem(b, f, number, desk);
}

}  // namespace

void BuildDesks(const WorldOptions& w, const PeopleOptions& p, LayoutBuilder& b) {
  const double X = w.floor_x_m, Y = w.floor_y_m;
  // Row centre y and frame yaw: yaw pi puts the user on the south side.
  const double rows[4][2] = {{1.7, kPi}, {2.4, 0.0}, {Y - 2.4, kPi}, {Y - 1.7, 0.0}};
  const int n = p.desks_per_row;
  Layout& L = b.layout();
  for (const auto& row : rows) {
    for (int k = 0; k < n; ++k) {
      DeskSpot d;
      const int number = static_cast<int>(L.desks.size()) + 1;
      d.frame = {X / 2 + (k - (n - 1) / 2.0) * 1.5, row[0], row[1]};
      d.desk_id = b.registry().Add("desk_" + std::to_string(number));
      const std::uint32_t monitor = b.registry().Add("monitor_" + std::to_string(number));
      d.chair_id = b.registry().Add("chair_" + std::to_string(number), Kind::kChair, number - 1);
      AddDesk(b, d.frame, row[1] != 0.0, number, d.desk_id, monitor);
      L.desks.push_back(d);
    }
  }
  for (int k = 0; k < p.count; ++k) {
    const std::string s = std::to_string(k + 1);
    DeskSpot& d = L.desks[static_cast<size_t>(k)];
    d.person_id = b.registry().Add("person_" + s, Kind::kPerson, k);
    d.laptop_id = b.registry().Add("laptop_" + s, Kind::kLaptop, k);
    d.bag_id = b.registry().Add("bag_" + s, Kind::kBag, k);
    d.mug_id = b.registry().Add("mug_" + s, Kind::kMug, k);
  }
}

}  // namespace evermap::sim::world
