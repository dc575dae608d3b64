// The simulated office's schedules, determinism, naming and world-file
// errors, checked against the rules stated in ini/worlds/office.ini and
// modules/sim/src/world/day_plan.h (day 1 = Monday 2026-11-02).
#include <gtest/gtest.h>

#include <chrono>
#include <set>

#include "evermap/core/error.h"
#include "test_world_util.h"

namespace evermap::sim {
namespace {

using testing::BoxesOf;
using testing::Edit;
using testing::MeanXy;
using testing::OfficeText;

// Nobody is ever off sick, so each person's day follows the rules exactly.
World NoAbsences() {
  return World::FromString(Edit(OfficeText(), "absence_probability", "absence_probability = 0"),
                           "office_no_absence.ini");
}

constexpr int kTuesday = 2, kWednesday = 3, kSunday = 7;

TEST(WorldFiles, EveryShippedWorldLoads) {
  // tests/core/test_ini_files skips ini/worlds/ (test_core cannot link sim);
  // every world file is loaded here instead.
  int n = 0;
  for (const auto& e :
       std::filesystem::directory_iterator(evermap::testing::SourceDir() / "ini/worlds")) {
    if (e.path().extension() != ".ini") continue;
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(World::Load(e.path().string()));
    ++n;
  }
  EXPECT_GE(n, 1);
}

TEST(WorldCalendar, DayOneIsTheEpochMonday) {
  const World w = World::Load(testing::OfficePath().string());
  EXPECT_EQ(w.epoch(), ParseIsoUtc("2026-11-02"));
  EXPECT_EQ(w.DayNumber(ParseIsoUtc("2026-11-02T00:00")), 1);
  EXPECT_EQ(w.DayNumber(ParseIsoUtc("2026-11-02T23:59:59")), 1);
  EXPECT_EQ(w.DayNumber(ParseIsoUtc("2026-11-28T10:00")), 27);
  EXPECT_EQ(w.DayNumber(ParseIsoUtc("2026-11-01T12:00")), 0);
  EXPECT_EQ(w.TimeOnDay(2, 9.5), ParseIsoUtc("2026-11-03T09:30"));
  EXPECT_EQ(w.Weekday(w.TimeOnDay(1, 12)), 0);
  EXPECT_EQ(w.Weekday(w.TimeOnDay(kTuesday, 12)), 1);
  EXPECT_EQ(w.Weekday(w.TimeOnDay(kSunday, 12)), 6);
}

TEST(WorldSchedule, PersonAtDeskInWorkingHoursOnly) {
  const World w = NoAbsences();
  const auto at = [&](int day, double h) { return w.TimeOnDay(day, h); };
  // person_7 does not attend the Tuesday meeting (attendees = 6).
  EXPECT_TRUE(w.IsPresent("person_7", at(kTuesday, 10)));
  EXPECT_FALSE(w.IsPresent("person_7", at(kTuesday, 12.5)));  // lunch 12:10 .. 12:50 at the latest
  EXPECT_FALSE(w.IsPresent("person_7", at(kTuesday, 2)));
  EXPECT_FALSE(w.IsPresent("person_7", at(kTuesday, 19)));
  EXPECT_FALSE(w.IsPresent("person_7", at(kSunday, 10)));
  EXPECT_TRUE(w.IsPresent("person_7", at(kWednesday, 15)));
  // And they sit at their own desk.
  const Scene s = w.SceneAt(at(kTuesday, 10));
  const auto person = BoxesOf(s, w.ObjectId("person_7"));
  const auto desk = BoxesOf(s, w.ObjectId("desk_7"));
  ASSERT_FALSE(person.empty());
  EXPECT_LT((MeanXy(person) - MeanXy(desk)).norm(), 1.2);
  // The hourly truth for a whole week agrees with IsPresent (no one at night).
  for (int day = 1; day <= 7; ++day) {
    for (int h = 0; h < 24; ++h) {
      if (h == 8 || h == 17) continue;  // arrival 8:00..9:00, leaving 17:00..18:00
      const bool working = day <= 5 && h >= 9 && h < 17 && h != 12;
      EXPECT_EQ(w.IsPresent("person_7", at(day, h + 0.5)), working) << day << " " << h;
    }
  }
}

TEST(WorldSchedule, TuesdayMeeting) {
  const World w = NoAbsences();
  const Ticks tue = w.TimeOnDay(kTuesday, 10), wed = w.TimeOnDay(kWednesday, 10);
  EXPECT_TRUE(w.IsPresent("meeting_chair_1", tue));
  EXPECT_TRUE(w.IsPresent("meeting_chair_4", tue));
  EXPECT_FALSE(w.IsPresent("meeting_chair_1", wed));
  EXPECT_FALSE(w.IsPresent("meeting_chair_1", w.TimeOnDay(kTuesday, 14)));
  EXPECT_TRUE(w.IsPresent("meeting_chair_2", w.TimeOnDay(kTuesday + 7, 10)));
  // Attendee person_1 sits at the meeting table on Tuesday, at the desk on Wednesday.
  const auto near = [&](Ticks t, const std::string& thing) {
    const Scene s = w.SceneAt(t);
    const auto p = BoxesOf(s, w.ObjectId("person_1"));
    return !p.empty() && (MeanXy(p) - MeanXy(BoxesOf(s, w.ObjectId(thing)))).norm() < 2.0;
  };
  EXPECT_TRUE(near(tue, "meeting_table"));
  EXPECT_TRUE(near(wed, "desk_1"));
  EXPECT_FALSE(near(tue, "desk_1"));
}

TEST(WorldSchedule, DeliveryBoxFromDay27ForTenDays) {
  const World w = World::Load(testing::OfficePath().string());
  EXPECT_FALSE(w.IsPresent("box_delivery", w.TimeOnDay(26, 12)));
  EXPECT_FALSE(w.IsPresent("box_delivery", w.TimeOnDay(27, 9.99)));
  EXPECT_TRUE(w.IsPresent("box_delivery", w.TimeOnDay(27, 10)));
  EXPECT_TRUE(w.IsPresent("box_delivery", w.TimeOnDay(28, 3)));
  EXPECT_TRUE(w.IsPresent("box_delivery", w.TimeOnDay(34, 12)));  // at least a week
  EXPECT_FALSE(w.IsPresent("box_delivery", w.TimeOnDay(38, 12)));
  EXPECT_EQ(BoxesOf(w.SceneAt(w.TimeOnDay(28, 3)), w.ObjectId("box_delivery")).size(), 1u);
  EXPECT_TRUE(BoxesOf(w.SceneAt(w.TimeOnDay(26, 3)), w.ObjectId("box_delivery")).empty());
}

TEST(WorldSchedule, DoorsClosedAtNightOpenInWorkingHours) {
  const World w = World::Load(testing::OfficePath().string());
  // Closed, the entrance leaf lies in the partition at x = 1.2 .. 1.3; open
  // it has swung into the hallway (x < 1.2).
  const auto leaf_x = [&](Ticks t) {
    return MeanXy(BoxesOf(w.SceneAt(t), w.ObjectId("door_entrance"))).x();
  };
  EXPECT_NEAR(leaf_x(w.TimeOnDay(kTuesday, 2)), 1.25, 0.06);
  EXPECT_NEAR(leaf_x(w.TimeOnDay(kTuesday, 22)), 1.25, 0.06);
  EXPECT_NEAR(leaf_x(w.TimeOnDay(kSunday, 12)), 1.25, 0.06);
  EXPECT_LT(leaf_x(w.TimeOnDay(kTuesday, 10)), 1.0);
  const auto ev = w.Events(w.TimeOnDay(kTuesday, 0), w.TimeOnDay(kTuesday + 1, 0));
  int opens = 0, closes = 0;
  for (const WorldEvent& e : ev) {
    if (e.object == "door_entrance" && e.change == "opens") {
      ++opens;
      EXPECT_EQ(e.time, w.TimeOnDay(kTuesday, 7));
    }
    if (e.object == "door_entrance" && e.change == "closes") {
      ++closes;
      EXPECT_EQ(e.time, w.TimeOnDay(kTuesday, 19.5));
    }
  }
  EXPECT_EQ(opens, 1);
  EXPECT_EQ(closes, 1);
}

TEST(WorldSchedule, DaylightAndLamps) {
  const World w = World::Load(testing::OfficePath().string());
  const auto light = [&](int day, double h) { return w.SceneAt(w.TimeOnDay(day, h)).lighting; };
  EXPECT_EQ(light(kTuesday, 2).daylight, 0.0f);
  EXPECT_EQ(light(kTuesday, 2).lamps, 0.0f);
  EXPECT_GE(light(kTuesday, 12).daylight, 0.59f);  // noon, cloudiness 0.4
  EXPECT_EQ(light(kTuesday, 12).lamps, 1.0f);
  EXPECT_EQ(light(kTuesday, 6.9).daylight, 0.0f);
  EXPECT_EQ(light(kTuesday, 17.5).daylight, 0.0f);
  EXPECT_GT(light(kTuesday, 9).daylight, 0.0f);
  EXPECT_LT(light(kTuesday, 9).daylight, light(kTuesday, 12).daylight);
  EXPECT_EQ(light(kTuesday, 18.5).lamps, 1.0f);
  EXPECT_EQ(light(kTuesday, 19.5).lamps, 0.0f);
  EXPECT_EQ(light(kTuesday, 20.5).lamps, 1.0f);  // the cleaners
  EXPECT_EQ(light(kSunday, 12).lamps, 0.0f);
  EXPECT_GT(light(kSunday, 12).daylight, 0.5f);
  EXPECT_EQ(light(kTuesday, 12).lamp_positions.size(), 12u);
  // Morning sun from the east, evening from the west.
  EXPECT_GT(light(kTuesday, 8).sun_direction.x(), 0.0);
  EXPECT_LT(light(kTuesday, 16).sun_direction.x(), 0.0);
}

TEST(WorldSchedule, ChairsMovedByUsersPushedInByCleaners) {
  const World w = NoAbsences();
  const auto chair = [&](int day, double h) {
    return BoxesOf(w.SceneAt(w.TimeOnDay(day, h)), w.ObjectId("chair_7"));
  };
  const auto same = [](const std::vector<Box>& a, const std::vector<Box>& b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), testing::SameBox);
  };
  const auto night = chair(kTuesday, 3);
  EXPECT_FALSE(same(night, chair(kTuesday, 10)));  // sitting
  EXPECT_FALSE(same(night, chair(kTuesday, 19)));  // left out after work
  EXPECT_TRUE(same(night, chair(kTuesday, 22)));   // the cleaners pushed it in
  EXPECT_TRUE(same(night, chair(kSunday, 12)));
  EXPECT_FALSE(same(chair(kTuesday, 10), chair(kWednesday, 10)));  // another day, another pose
  // An unused desk's chair never moves.
  const auto free = [&](int day, double h) {
    return BoxesOf(w.SceneAt(w.TimeOnDay(day, h)), w.ObjectId("chair_16"));
  };
  EXPECT_TRUE(same(free(kTuesday, 3), free(kTuesday, 10)));
}

TEST(WorldSchedule, CleaningCartOnWorkingEvenings) {
  const World w = World::Load(testing::OfficePath().string());
  EXPECT_TRUE(w.IsPresent("cleaning_cart", w.TimeOnDay(kTuesday, 20.5)));
  EXPECT_FALSE(w.IsPresent("cleaning_cart", w.TimeOnDay(kTuesday, 21.5)));
  EXPECT_FALSE(w.IsPresent("cleaning_cart", w.TimeOnDay(kTuesday, 19.5)));
  EXPECT_FALSE(w.IsPresent("cleaning_cart", w.TimeOnDay(kSunday, 20.5)));
}

TEST(WorldSchedule, AbsencesHappenButRarely) {
  const World w = World::Load(testing::OfficePath().string());
  int present = 0, total = 0;
  for (int day = 1; day <= 56; ++day) {
    if (w.Weekday(w.TimeOnDay(day, 0)) >= 5) continue;
    for (int k = 1; k <= 12; ++k, ++total)
      present += w.IsPresent("person_" + std::to_string(k), w.TimeOnDay(day, 15));
  }
  EXPECT_GT(present, 0.84 * total);
  EXPECT_LT(present, 0.99 * total);
}

TEST(WorldDrift, PostersReplacedAndPlantGrows) {
  const World w = World::Load(testing::OfficePath().string());
  const auto seed_of = [&](int day, int k) {
    return BoxesOf(w.SceneAt(w.TimeOnDay(day, 12)), w.ObjectId("poster_" + std::to_string(k)))
        .at(0)
        .material.seed;
  };
  for (int k = 1; k <= 6; ++k) {
    std::set<std::uint32_t> looks;
    for (int day = 1; day <= 63; ++day) looks.insert(seed_of(day, k));
    EXPECT_GE(looks.size(), 3u) << k;  // 21-day period over 63 days
    EXPECT_LE(looks.size(), 4u) << k;
  }
  const auto ev = w.Events(w.TimeOnDay(1, 0), w.TimeOnDay(64, 0));
  int replaced = 0;
  for (const WorldEvent& e : ev) {
    if (e.change != "replaced") continue;
    ++replaced;
    const auto id = w.ObjectId(e.object);
    EXPECT_NE(BoxesOf(w.SceneAt(e.time - 1), id).at(0).material.seed,
              BoxesOf(w.SceneAt(e.time), id).at(0).material.seed);
  }
  EXPECT_GE(replaced, 12);
  const auto height = [&](int day) {
    double top = 0;
    for (const Box& b : BoxesOf(w.SceneAt(w.TimeOnDay(day, 12)), w.ObjectId("plant_1")))
      top = std::max(top, b.centre.z() + b.half_size.z());
    return top;
  };
  EXPECT_LT(height(1), height(30));
  EXPECT_NEAR(height(31) - height(1), 0.3, 0.05);
  EXPECT_LE(height(400), 1.65);
}

TEST(WorldDeterminism, SameTimeSameScene) {
  const World a = World::Load(testing::OfficePath().string());
  const World b = World::FromString(OfficeText(), "copy.ini");
  for (double h : {2.0, 9.0, 10.0, 12.5, 15.25, 20.4}) {
    for (int day : {1, 2, 6, 27, 30}) {
      const Ticks t = a.TimeOnDay(day, h);
      EXPECT_TRUE(testing::SameScene(a.SceneAt(t), a.SceneAt(t))) << day << " " << h;
      EXPECT_TRUE(testing::SameScene(a.SceneAt(t), b.SceneAt(t))) << day << " " << h;
    }
  }
  EXPECT_EQ(a.Events(a.TimeOnDay(1, 0), a.TimeOnDay(8, 0)),
            b.Events(b.TimeOnDay(1, 0), b.TimeOnDay(8, 0)));
  // A different seed gives a different office day.
  const World c = World::FromString(Edit(OfficeText(), "seed", "seed = 7"), "seed7.ini");
  EXPECT_FALSE(testing::SameScene(a.SceneAt(a.TimeOnDay(2, 10)), c.SceneAt(c.TimeOnDay(2, 10))));
}

TEST(WorldObjects, StableNamesAndIds) {
  const World w = World::Load(testing::OfficePath().string());
  EXPECT_EQ(w.ObjectId("structure"), 0u);
  EXPECT_EQ(w.ObjectName(0), "structure");
  EXPECT_EQ(w.ObjectId("no_such_thing"), 0u);
  EXPECT_EQ(w.ObjectName(1000000), "");
  EXPECT_FALSE(w.IsPresent("no_such_thing", w.TimeOnDay(2, 10)));
  for (const char* name :
       {"person_3", "chair_3", "door_entrance", "door_storeroom", "box_delivery", "mug_2",
        "laptop_12", "bag_1", "poster_5", "plant_1", "meeting_chair_2", "cleaning_cart", "desk_16",
        "monitor_1", "fridge", "shelf_1", "island", "lamps"}) {
    const std::uint32_t id = w.ObjectId(name);
    EXPECT_NE(id, 0u) << name;
    EXPECT_EQ(w.ObjectName(id), name);
  }
  const auto& names = w.object_names();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  // Every box of every scene belongs to a named object.
  const Scene s = w.SceneAt(w.TimeOnDay(30, 10));
  for (const Box& b : s.boxes) EXPECT_LT(b.object_id, names.size());
}

TEST(WorldPerformance, SceneAtIsFastAndSmall) {
  const World w = World::Load(testing::OfficePath().string());
  const int n = 2000;
  size_t boxes = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) {
    const Scene s = w.SceneAt(w.TimeOnDay(1 + i % 40, 0.01 * (i * 37 % 2400)));
    boxes = std::max(boxes, s.boxes.size());
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() /
      n;
  EXPECT_LT(ms, 1.0) << ms << " ms per SceneAt";
  EXPECT_LT(boxes, 2000u);
  EXPECT_GT(boxes, 300u);
}

// --- world-file errors ------------------------------------------------------

std::string ErrorOf(const std::string& text) {
  try {
    World::FromString(text, "bad_office.ini");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(WorldConfigErrors, UnknownKey) {
  const std::string what = ErrorOf(Edit(OfficeText(), "count", "count = 12\nfavourite_colour = 3"));
  EXPECT_NE(what.find("bad_office.ini"), std::string::npos) << what;
  EXPECT_NE(what.find("people"), std::string::npos) << what;
  EXPECT_NE(what.find("favourite_colour"), std::string::npos) << what;
}

TEST(WorldConfigErrors, UnknownSection) {
  const std::string what = ErrorOf(OfficeText() + "\n[robots]\ncount = 3\n");
  EXPECT_NE(what.find("robots"), std::string::npos) << what;
}

TEST(WorldConfigErrors, MalformedValue) {
  const std::string what = ErrorOf(Edit(OfficeText(), "seed", "seed = 12xyz"));
  EXPECT_NE(what.find("bad_office.ini"), std::string::npos) << what;
  EXPECT_NE(what.find("[world]"), std::string::npos) << what;
  EXPECT_NE(what.find("seed"), std::string::npos) << what;
  EXPECT_NE(what.find("12xyz"), std::string::npos) << what;
  EXPECT_NE(ErrorOf(Edit(OfficeText(), "epoch", "epoch = 2026-13-45")).find("epoch"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Edit(OfficeText(), "node_3", "node_3 = 11.15")).find("node_3"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Edit(OfficeText(), "weekday", "weekday = someday")).find("weekday"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Edit(OfficeText(), "cloudiness", "cloudiness = 1.5")).find("cloudiness"),
            std::string::npos);
}

TEST(WorldConfigErrors, MissingRequiredKey) {
  const std::string what = ErrorOf(Edit(OfficeText(), "lunch_end_h", ""));
  EXPECT_NE(what.find("lunch_end_h"), std::string::npos) << what;
  EXPECT_NE(what.find("[people]"), std::string::npos) << what;
  EXPECT_NE(ErrorOf(Edit(OfficeText(), "kitchen_yaw_deg", "")).find("kitchen_yaw_deg"),
            std::string::npos);
}

TEST(WorldConfigErrors, InconsistentSchedulesAndBlockedPlaces) {
  EXPECT_NE(ErrorOf(Edit(OfficeText(), "start_h = 20", "start_h = 17")).find("start_h"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Edit(OfficeText(), "attendees", "attendees = 13")).find("attendees"),
            std::string::npos);
  // A place inside the kitchen table, a route node inside the island.
  const std::string place = ErrorOf(Edit(OfficeText(), "kitchen_xy", "kitchen_xy = 2.6, 9.0"));
  EXPECT_NE(place.find("kitchen_xy"), std::string::npos) << place;
  EXPECT_NE(place.find("kitchen_table"), std::string::npos) << place;
  const std::string route = ErrorOf(Edit(OfficeText(), "node_10", "node_10 = 10.0, 6.0"));
  EXPECT_NE(route.find("node_10"), std::string::npos) << route;
  EXPECT_NE(route.find("island"), std::string::npos) << route;
}

}  // namespace
}  // namespace evermap::sim
