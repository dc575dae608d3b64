// The office layout against its geometric promises (everything on the floor,
// places and route clear of furniture at all times) and the event log
// against IsPresent and SceneAt.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "test_world_util.h"

namespace evermap::sim {
namespace {

using testing::BoxesOf;
using testing::FootprintDistance;
using testing::InRobotBand;

const World& Office() {
  static const World w = World::Load(testing::OfficePath().string());
  return w;
}

// The sample week: day 27 (Saturday, the delivery) to day 33 (Friday),
// including the Tuesday meeting on day 30.
constexpr int kFirstDay = 27, kLastDay = 33;

// Every distinct state of the week: just before and at every event, plus a
// grid every hour.
std::vector<Ticks> WeekStates(const World& w) {
  std::set<Ticks> times;
  const Ticks from = w.TimeOnDay(kFirstDay, 0), to = w.TimeOnDay(kLastDay + 1, 0);
  for (Ticks t = from; t < to; t += 3600 * kTicksPerSecond) times.insert(t);
  for (const WorldEvent& e : w.Events(from, to)) {
    times.insert(e.time);
    times.insert(e.time - 1);
  }
  return {times.begin(), times.end()};
}

TEST(WorldLayout, PlacesAndRouteAsPromised) {
  const World& w = Office();
  const auto& places = w.places();
  ASSERT_EQ(places.size(), 8u);
  std::set<std::string> names;
  for (const Place& p : places) names.insert(p.name);
  EXPECT_EQ(names.size(), 8u);
  for (const char* n : {"kitchen", "meeting", "desk_north", "desk_south", "printer", "entrance",
                        "shelves", "sofa"}) {
    EXPECT_TRUE(names.contains(n)) << n;
  }
  const auto& r = w.route();
  ASSERT_EQ(r.size(), 10u);
  double length = 0;
  for (size_t i = 0; i < r.size(); ++i) length += (r[(i + 1) % r.size()].xy - r[i].xy).norm();
  EXPECT_GE(length, 17.0);
  EXPECT_LE(length, 23.0);
}

TEST(WorldLayout, EverythingOnTheFloorAtAllTimes) {
  const World& w = Office();
  const Eigen::Vector2d lo = w.floor_min(), hi = w.floor_max();
  EXPECT_EQ(lo, Eigen::Vector2d(0, 0));
  EXPECT_EQ(hi, Eigen::Vector2d(20, 12));
  for (Ticks t : WeekStates(w)) {
    for (const Box& b : w.SceneAt(t).boxes) {
      ASSERT_TRUE((b.half_size.array() > 0).all());
      const double c = std::abs(std::cos(b.yaw)), s = std::abs(std::sin(b.yaw));
      const double ex = c * b.half_size.x() + s * b.half_size.y();
      const double ey = s * b.half_size.x() + c * b.half_size.y();
      ASSERT_GE(b.centre.x() - ex, lo.x() - 1e-9) << w.ObjectName(b.object_id);
      ASSERT_LE(b.centre.x() + ex, hi.x() + 1e-9) << w.ObjectName(b.object_id);
      ASSERT_GE(b.centre.y() - ey, lo.y() - 1e-9) << w.ObjectName(b.object_id);
      ASSERT_LE(b.centre.y() + ey, hi.y() + 1e-9) << w.ObjectName(b.object_id);
      ASSERT_GE(b.centre.z() - b.half_size.z(), -0.05 - 1e-9);
      ASSERT_LE(b.centre.z() + b.half_size.z(), 2.85 + 1e-9);
    }
  }
}

TEST(WorldLayout, PlacesAndRouteStayClearAllWeek) {
  const World& w = Office();
  // Points to keep clear: the places, and the route polygon every 5 cm.
  std::vector<std::pair<Eigen::Vector2d, std::string>> points;
  for (const Place& p : w.places()) points.emplace_back(p.xy, p.name);
  const auto& r = w.route();
  for (size_t i = 0; i < r.size(); ++i) {
    const Eigen::Vector2d a = r[i].xy, b = r[(i + 1) % r.size()].xy;
    const int n = static_cast<int>(std::ceil((b - a).norm() / 0.05));
    for (int s = 0; s < n; ++s)
      points.emplace_back(a + (b - a) * (double(s) / n), "route segment " + std::to_string(i + 1));
  }
  const std::uint32_t delivery = w.ObjectId("box_delivery");
  std::map<std::string, double> closest;  // object -> nearest approach to the route
  bool saw_delivery = false;
  const Scene reference = w.SceneAt(w.TimeOnDay(kFirstDay, 0));
  bool first = true;
  for (Ticks t : WeekStates(w)) {
    const Scene scene = w.SceneAt(t);
    // Boxes identical to the reference (the fixed layout comes first) need
    // checking only once.
    size_t skip = 0;
    while (!first && skip < scene.boxes.size() && skip < reference.boxes.size() &&
           testing::SameBox(scene.boxes[skip], reference.boxes[skip])) {
      ++skip;
    }
    first = false;
    for (size_t k = skip; k < scene.boxes.size(); ++k) {
      const Box& b = scene.boxes[k];
      if (!InRobotBand(b)) continue;
      saw_delivery |= b.object_id == delivery;
      double route_min = 1e9;
      for (size_t i = 0; i < points.size(); ++i) {
        const double d = FootprintDistance(b, points[i].first);
        ASSERT_GE(d, 0.35) << points[i].second << " blocked by " << w.ObjectName(b.object_id)
                           << " at " << FormatIsoUtc(t);
        if (i >= w.places().size()) route_min = std::min(route_min, d);
      }
      auto [it, _] = closest.emplace(w.ObjectName(b.object_id), route_min);
      it->second = std::min(it->second, route_min);
    }
  }
  EXPECT_TRUE(saw_delivery);
  // The route keeps 0.6 m from all furniture; only the delivered parcel comes
  // closer (it is meant to change the view beside the corridor).
  for (const auto& [object, d] : closest) {
    if (object == "box_delivery") {
      EXPECT_LT(d, 0.6);
    } else {
      EXPECT_GE(d, 0.6) << object;
    }
  }
}

TEST(WorldEvents, SortedInsideTheIntervalAndConsistentWithPresence) {
  const World& w = Office();
  const Ticks from = w.TimeOnDay(kFirstDay, 0) + 1234, to = w.TimeOnDay(kLastDay + 1, 0) - 777;
  const auto ev = w.Events(from, to);
  ASSERT_GT(ev.size(), 500u);
  std::set<std::string> verbs;
  for (size_t i = 0; i < ev.size(); ++i) {
    const WorldEvent& e = ev[i];
    verbs.insert(e.change);
    ASSERT_GE(e.time, from);
    ASSERT_LT(e.time, to);
    if (i > 0) {
      ASSERT_TRUE(ev[i - 1].time < e.time ||
                  (ev[i - 1].time == e.time && ev[i - 1].object <= e.object));
    }
    const bool before = w.IsPresent(e.object, e.time - 1), after = w.IsPresent(e.object, e.time);
    SCOPED_TRACE(e.object + " " + e.change + " " + e.detail + " at " + FormatIsoUtc(e.time));
    if (e.change == "arrives" || e.change == "appears") {
      EXPECT_FALSE(before);
      EXPECT_TRUE(after);
    } else if (e.change == "leaves" || e.change == "vanishes") {
      EXPECT_TRUE(before);
      EXPECT_FALSE(after);
    } else {
      EXPECT_TRUE(before);
      EXPECT_TRUE(after);
      // A move, a door, a poster: the object's boxes change at that instant.
      if (e.object != "lamps") {
        const auto a = BoxesOf(w.SceneAt(e.time - 1), w.ObjectId(e.object));
        const auto b = BoxesOf(w.SceneAt(e.time), w.ObjectId(e.object));
        EXPECT_FALSE(a.size() == b.size() &&
                     std::equal(a.begin(), a.end(), b.begin(), testing::SameBox));
      }
    }
  }
  for (const char* v : {"arrives", "leaves", "moves", "appears", "vanishes", "opens", "closes",
                        "switches_on", "switches_off"}) {
    EXPECT_TRUE(verbs.contains(v)) << v;
  }
  // Empty and reversed intervals.
  EXPECT_TRUE(w.Events(from, from).empty());
  EXPECT_TRUE(w.Events(to, from).empty());
}

TEST(WorldEvents, EveryPresenceFlipIsLoggedAndSceneAgrees) {
  const World& w = Office();
  const Ticks from = w.TimeOnDay(kFirstDay, 0), to = w.TimeOnDay(kLastDay + 1, 0);
  const Ticks step = 10 * 60 * kTicksPerSecond;
  const auto ev = w.Events(from, to);
  const auto& names = w.object_names();
  std::vector<bool> was(names.size());
  for (size_t id = 0; id < names.size(); ++id) was[id] = w.IsPresent(names[id], from);
  for (Ticks t = from + step; t < to; t += step) {
    const Scene s = w.SceneAt(t);
    std::vector<bool> in_scene(names.size(), false);
    for (const Box& b : s.boxes) in_scene[b.object_id] = true;
    for (size_t id = 0; id < names.size(); ++id) {
      const bool now = w.IsPresent(names[id], t);
      ASSERT_EQ(in_scene[id], now) << names[id] << " at " << FormatIsoUtc(t);
      if (now != was[id]) {
        const bool logged = std::any_of(ev.begin(), ev.end(), [&](const WorldEvent& e) {
          return e.object == names[id] && e.time > t - step && e.time <= t;
        });
        EXPECT_TRUE(logged) << names[id] << " changed before " << FormatIsoUtc(t)
                            << " without an event";
      }
      was[id] = now;
    }
  }
}

}  // namespace
}  // namespace evermap::sim
