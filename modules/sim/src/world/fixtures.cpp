#include "world/fixtures.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "world/hashing.h"

namespace evermap::sim::world {

namespace {

constexpr double kPi = std::numbers::pi;

void AddDoor(std::vector<Box>& out, const DoorSpot& d, bool open, std::uint32_t seed) {
  const Pose2 f{d.hinge.x(), d.hinge.y(), open ? d.open_yaw : d.closed_yaw};
  const double w = d.width_m;
  out.push_back(LocalBox(f, {w / 2, 0, 1.05}, {w / 2, 0.022, 1.045},
                         Mat(Texture::kWood, 0.55f, 0.38f, 0.24f, seed, 0.06f), d.id));
  out.push_back(LocalBox(f, {w - 0.1, 0, 1.0}, {0.07, 0.05, 0.015},
                         Mat(Texture::kMetal, 0.7f, 0.7f, 0.72f, seed + 1), d.id));
}

}  // namespace

int CartStop(const WorldConfig& c, const Interval& cart, Ticks t) {
  const auto n = static_cast<Ticks>(c.cleaning.stops.size());
  const Ticks span = cart.end - cart.begin;
  return static_cast<int>(std::min<Ticks>(n - 1, (t - cart.begin) * n / span));
}

Ticks CartStopStart(const WorldConfig& c, const Interval& cart, int stop) {
  const auto n = static_cast<Ticks>(c.cleaning.stops.size());
  const Ticks span = cart.end - cart.begin;
  // Smallest t with (t - begin) * n / span >= stop.
  return cart.begin + (stop * span + n - 1) / n;
}

void AddDoors(std::vector<Box>& out, const Layout& layout, const DayPlan& plan, Ticks t) {
  AddDoor(out, layout.entrance, plan.entrance_open && plan.entrance_open->Contains(t), 11);
  AddDoor(out, layout.storeroom, plan.storeroom_open && plan.storeroom_open->Contains(t), 12);
}

void AddCart(std::vector<Box>& out, const WorldConfig& c, const Layout& layout, const DayPlan& plan,
             Ticks t) {
  if (!plan.cart || !plan.cart->Contains(t)) return;
  const Eigen::Vector2d xy = c.cleaning.stops[static_cast<size_t>(CartStop(c, *plan.cart, t))];
  const Pose2 f{xy.x(), xy.y(), 0.0};
  const std::uint32_t id = layout.cart_id;
  out.push_back(LocalBox(f, {0, 0, 0.35}, {0.45, 0.25, 0.3},
                         Mat(Texture::kMetal, 0.3f, 0.35f, 0.6f, 21), id));
  out.push_back(LocalBox(f, {-0.2, 0, 0.85}, {0.2, 0.2, 0.2},
                         Mat(Texture::kPlain, 0.9f, 0.8f, 0.1f, 22), id));
  out.push_back(LocalBox(f, {0.25, 0, 0.75}, {0.15, 0.15, 0.1},
                         Mat(Texture::kCardboard, 0.7f, 0.55f, 0.35f, 23), id));
  out.push_back(LocalBox(f, {0.38, 0.18, 0.9}, {0.015, 0.015, 0.55},
                         Mat(Texture::kWood, 0.6f, 0.45f, 0.3f, 24), id));
}

Lighting LightingAt(const WorldConfig& c, const Calendar& cal, const Layout& layout,
                    const DayPlan& plan, Ticks t) {
  Lighting l;
  const LightingOptions& o = c.lighting;
  const double hour = TicksToSeconds(t - cal.DayStart(plan.day)) / 3600.0;
  const double f = (hour - o.sunrise_h) / (o.sunset_h - o.sunrise_h);
  if (f > 0.0 && f < 1.0) {
    const double cloud = 1.0 - o.cloudiness * Unit(Hash(c.world.seed, Purpose::kCloud, {plan.day}));
    const double s = std::sin(kPi * f);
    l.daylight = static_cast<float>(s * cloud);
    l.sun_direction = {std::cos(kPi * f), -s, 0.15 + 0.6 * s};
  } else {
    l.sun_direction = {0.0, -1.0, 0.3};
  }
  const bool on = std::any_of(plan.lamps_on.begin(), plan.lamps_on.end(),
                              [t](const Interval& i) { return i.Contains(t); });
  l.lamps = on ? 1.0f : 0.0f;
  l.ambient = 0.15f + 0.1f * std::max(l.daylight, l.lamps);
  l.lamp_positions = layout.lamp_positions;
  return l;
}

}  // namespace evermap::sim::world
