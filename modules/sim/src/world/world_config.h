// The world file (ini/worlds/office.ini) as typed options, one struct per
// section. Every time of day is in hours since local (UTC) midnight; every
// duration written in minutes or days says so in its name.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "evermap/core/time.h"
#include "evermap/sim/world.h"

namespace evermap::config {
class IniFile;
class IniSection;
}  // namespace evermap::config

namespace evermap::sim::world {

// [world]
struct WorldOptions {
  std::string name;
  std::uint64_t seed = 0;
  Ticks epoch = 0;  // a midnight UTC: day 1
  double floor_x_m = 20.0;
  double floor_y_m = 12.0;
  double wall_height_m = 2.8;
  static WorldOptions FromConfig(const config::IniSection& s);
  std::optional<std::string> Validate() const;
};

// [people]: who works at the desks, and what they bring.
struct PeopleOptions {
  int desks_per_row = 4;  // 4 rows of desks
  int count = 12;         // people; person k sits at desk k
  double work_start_h = 8.5;
  double work_end_h = 17.5;
  double arrival_jitter_min = 30;  // arrival and leaving, uniform +-
  double lunch_start_h = 12.0;
  double lunch_end_h = 13.0;
  double lunch_jitter_min = 10;
  double absence_probability = 0.08;  // per person and working day
  double laptop_probability = 0.5;
  double bag_probability = 0.7;
  double mug_probability = 0.8;
  static PeopleOptions FromConfig(const config::IniSection& s);
  std::optional<std::string> Validate() const;
};

// [meeting]: the weekly meeting in the meeting area.
struct MeetingOptions {
  int weekday = 1;  // 0 = Monday
  double start_h = 9.5;
  double end_h = 11.0;
  int attendees = 6;     // persons 1..attendees
  int extra_chairs = 4;  // brought in 15 min before, taken away 15 min after
  static MeetingOptions FromConfig(const config::IniSection& s);
  std::optional<std::string> Validate() const;
};

// [doors]: open on working days in [open_h, close_h), closed otherwise.
struct DoorOptions {
  double entrance_open_h = 7.0;
  double entrance_close_h = 19.5;
  double storeroom_open_h = 8.0;
  double storeroom_close_h = 18.0;
  static DoorOptions FromConfig(const config::IniSection& s);
  std::optional<std::string> Validate() const;
};

// [cleaning]: the cleaning cart visits its stops in turn on working days.
struct CleaningOptions {
  double start_h = 20.0;
  double end_h = 21.0;
  std::vector<Eigen::Vector2d> stops;
  static CleaningOptions FromConfig(const config::IniSection& s);
  std::optional<std::string> Validate() const;
};

// [lighting]
struct LightingOptions {
  double sunrise_h = 7.0;
  double sunset_h = 17.0;
  double lamps_on_h = 7.5;  // working days; also on while cleaning
  double lamps_off_h = 19.0;
  double cloudiness = 0.4;  // daylight scaled by 1 - cloudiness * U(day)
  static LightingOptions FromConfig(const config::IniSection& s);
  std::optional<std::string> Validate() const;
};

// [drift]: slow changes over weeks.
struct DriftOptions {
  int poster_period_days = 21;  // each poster replaced every N days (own phase)
  double poster_change_h = 7.0;
  double plant_height_m = 0.6;  // plant_1 on day 1
  double plant_growth_mm_per_day = 10.0;
  double plant_max_height_m = 1.6;
  static DriftOptions FromConfig(const config::IniSection& s);
  std::optional<std::string> Validate() const;
};

// [delivery]: the one-off parcel.
struct DeliveryOptions {
  int day = 27;   // day number of arrival (day 1 = epoch)
  int days = 10;  // removed on day `day + days`
  double arrive_h = 10.0;
  double remove_h = 16.0;
  Eigen::Vector2d xy{14.45, 5.5};
  double yaw_rad = 0.0;
  double size_m = 0.8;
  static DeliveryOptions FromConfig(const config::IniSection& s);
  std::optional<std::string> Validate() const;
};

struct WorldConfig {
  std::string source;  // file name for messages
  WorldOptions world;
  PeopleOptions people;
  MeetingOptions meeting;
  DoorOptions doors;
  CleaningOptions cleaning;
  LightingOptions lighting;
  DriftOptions drift;
  DeliveryOptions delivery;
  std::vector<Place> places;
  std::vector<RouteNode> route;
};

// Reads every section strictly (ExpectAllConsumed at the end) and checks the
// rules that span sections (people leave before the cleaners come, ...).
// ConfigError naming file, section and key.
WorldConfig ReadWorldConfig(const config::IniFile& ini);

}  // namespace evermap::sim::world
