// INI -> WorldConfig. Every key is required: the world file is the one place
// that states the world, so nothing hides in code defaults.
#include "world/world_config.h"

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "world/calendar.h"

namespace evermap::sim::world {

using config::Range;

namespace {

const Range kHour = Range::Closed(0, 24);

Eigen::Vector2d GetXy(const config::IniSection& s, const std::string& key) {
  const std::vector<double> v = s.GetDoubleList(key, Range::Closed(-1000, 1000));
  if (v.size() != 2) {
    config::ThrowInvalidOptions(
        s, key + " has " + std::to_string(v.size()) + " numbers: expected \"x, y\" in metres");
  }
  return {v[0], v[1]};
}

// [section] keys <prefix>1, <prefix>2, ... until the first missing one.
std::vector<Eigen::Vector2d> GetNumberedXy(const config::IniSection& s, const std::string& prefix) {
  std::vector<Eigen::Vector2d> out;
  for (int k = 1; s.Has(prefix + std::to_string(k)); ++k) {
    out.push_back(GetXy(s, prefix + std::to_string(k)));
  }
  return out;
}

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() > suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::vector<Place> ReadPlaces(const config::IniSection& s) {
  // Each place is "<name>_xy = x, y" plus "<name>_yaw_deg = a"; any other key
  // stays unread and ExpectAllConsumed reports it.
  std::vector<Place> places;
  for (const std::string& key : s.Keys()) {
    if (!EndsWith(key, "_xy")) continue;
    Place p;
    p.name = key.substr(0, key.size() - 3);
    p.xy = GetXy(s, key);
    p.yaw = s.GetAngleDeg(p.name + "_yaw_deg", Range::Closed(-360, 360));
    places.push_back(p);
  }
  if (places.empty()) config::ThrowInvalidOptions(s, "no places (expected <name>_xy keys)");
  return places;
}

std::vector<RouteNode> ReadRoute(const config::IniSection& s) {
  std::vector<RouteNode> route;
  for (const Eigen::Vector2d& xy : GetNumberedXy(s, "node_")) route.push_back({xy});
  if (route.size() < 3) {
    config::ThrowInvalidOptions(s, "node_1, node_2, ... must give at least 3 route nodes (found " +
                                       std::to_string(route.size()) + ")");
  }
  return route;
}

void Require(bool ok, const std::string& where, const std::string& message) {
  if (!ok) config::ThrowInvalidOptions(where, message);
}

// Rules spanning sections; each message names both keys involved.
void CheckAcrossSections(const WorldConfig& c) {
  const std::string& w = c.source;
  const PeopleOptions& p = c.people;
  const double jit_h = p.arrival_jitter_min / 60.0;
  const double lunch_jit_h = p.lunch_jitter_min / 60.0;
  Require(p.work_start_h + jit_h < p.lunch_start_h - lunch_jit_h, w + " [people]",
          "work_start_h + arrival_jitter_min must be before lunch_start_h - lunch_jitter_min");
  Require(p.lunch_end_h + lunch_jit_h < p.work_end_h - jit_h, w + " [people]",
          "lunch_end_h + lunch_jitter_min must be before work_end_h - arrival_jitter_min");
  Require(p.work_end_h + jit_h < c.cleaning.start_h, w + " [cleaning]",
          "start_h = " + config::FormatNumber(c.cleaning.start_h) +
              ": must be after [people] work_end_h + arrival_jitter_min (chairs are pushed in "
              "after everybody left)");
  Require(p.count <= 4 * p.desks_per_row, w + " [people]",
          "count = " + std::to_string(p.count) + ": must be <= 4 * desks_per_row (desks)");
  const MeetingOptions& m = c.meeting;
  Require(m.attendees <= p.count, w + " [meeting]",
          "attendees = " + std::to_string(m.attendees) + ": must be <= [people] count");
  Require(m.attendees <= 4 + m.extra_chairs, w + " [meeting]",
          "attendees = " + std::to_string(m.attendees) + ": must be <= 4 seats + extra_chairs");
  Require(m.end_h <= p.lunch_start_h - lunch_jit_h, w + " [meeting]",
          "end_h = " + config::FormatNumber(m.end_h) +
              ": the meeting must end before [people] lunch_start_h - lunch_jitter_min");
}

}  // namespace

WorldOptions WorldOptions::FromConfig(const config::IniSection& s) {
  WorldOptions o;
  o.name = s.GetString("name");
  o.seed = static_cast<std::uint64_t>(s.GetInt("seed", Range::NonNegative()));
  const std::string epoch = s.GetString("epoch");
  try {
    o.epoch = ParseIsoUtc(epoch);
  } catch (const Error&) {
    config::ThrowInvalidOptions(
        s, "epoch = " + config::QuoteValue(epoch) + ": expected a date like 2026-11-02");
  }
  o.floor_x_m = s.GetDouble("floor_x_m", Range::Closed(18, 40));
  o.floor_y_m = s.GetDouble("floor_y_m", Range::Closed(11, 30));
  o.wall_height_m = s.GetDouble("wall_height_m", Range::Closed(2.4, 4));
  return o;
}

std::optional<std::string> WorldOptions::Validate() const {
  return config::Validator()
      .Check(!name.empty(), "name", name, "must not be empty")
      .Check(FloorMod(epoch, kTicksPerDay) == 0, "epoch", FormatIsoUtc(epoch),
             "must be a midnight (UTC)")
      .Error();
}

PeopleOptions PeopleOptions::FromConfig(const config::IniSection& s) {
  PeopleOptions o;
  o.desks_per_row = static_cast<int>(s.GetInt("desks_per_row", Range::Closed(1, 5)));
  o.count = static_cast<int>(s.GetInt("count", Range::Closed(0, 20)));
  o.work_start_h = s.GetDouble("work_start_h", kHour);
  o.work_end_h = s.GetDouble("work_end_h", kHour);
  o.arrival_jitter_min = s.GetDouble("arrival_jitter_min", Range::Closed(0, 120));
  o.lunch_start_h = s.GetDouble("lunch_start_h", kHour);
  o.lunch_end_h = s.GetDouble("lunch_end_h", kHour);
  o.lunch_jitter_min = s.GetDouble("lunch_jitter_min", Range::Closed(0, 60));
  o.absence_probability = s.GetDouble("absence_probability", Range::Closed(0, 1));
  o.laptop_probability = s.GetDouble("laptop_probability", Range::Closed(0, 1));
  o.bag_probability = s.GetDouble("bag_probability", Range::Closed(0, 1));
  o.mug_probability = s.GetDouble("mug_probability", Range::Closed(0, 1));
  return o;
}

std::optional<std::string> PeopleOptions::Validate() const {
  return config::Validator()
      .Check(work_start_h < work_end_h, "work_start_h", work_start_h, "must be < work_end_h")
      .Check(lunch_start_h < lunch_end_h, "lunch_start_h", lunch_start_h, "must be < lunch_end_h")
      .Check(work_start_h - arrival_jitter_min / 60.0 >= 0.5, "work_start_h", work_start_h,
             "minus arrival_jitter_min must be >= 0.5")
      .Error();
}

MeetingOptions MeetingOptions::FromConfig(const config::IniSection& s) {
  MeetingOptions o;
  static constexpr const char* kDays[] = {"monday", "tuesday",  "wednesday", "thursday",
                                          "friday", "saturday", "sunday"};
  const std::string day = s.GetChoice(
      "weekday", {"monday", "tuesday", "wednesday", "thursday", "friday", "saturday", "sunday"});
  for (int k = 0; k < 7; ++k) {
    if (day == kDays[k]) o.weekday = k;
  }
  o.start_h = s.GetDouble("start_h", kHour);
  o.end_h = s.GetDouble("end_h", kHour);
  o.attendees = static_cast<int>(s.GetInt("attendees", Range::Closed(0, 8)));
  o.extra_chairs = static_cast<int>(s.GetInt("extra_chairs", Range::Closed(0, 4)));
  return o;
}

std::optional<std::string> MeetingOptions::Validate() const {
  return config::Validator()
      .Check(weekday < 5, "weekday", weekday, "must be a working day (monday..friday)")
      .Check(start_h < end_h, "start_h", start_h, "must be < end_h")
      .Check(start_h >= 0.5, "start_h", start_h, "must be >= 0.5 (chairs arrive 15 min before)")
      .Error();
}

DoorOptions DoorOptions::FromConfig(const config::IniSection& s) {
  DoorOptions o;
  o.entrance_open_h = s.GetDouble("entrance_open_h", kHour);
  o.entrance_close_h = s.GetDouble("entrance_close_h", kHour);
  o.storeroom_open_h = s.GetDouble("storeroom_open_h", kHour);
  o.storeroom_close_h = s.GetDouble("storeroom_close_h", kHour);
  return o;
}

std::optional<std::string> DoorOptions::Validate() const {
  return config::Validator()
      .Check(entrance_open_h < entrance_close_h, "entrance_open_h", entrance_open_h,
             "must be < entrance_close_h")
      .Check(storeroom_open_h < storeroom_close_h, "storeroom_open_h", storeroom_open_h,
             "must be < storeroom_close_h")
      .Error();
}

CleaningOptions CleaningOptions::FromConfig(const config::IniSection& s) {
  CleaningOptions o;
  o.start_h = s.GetDouble("start_h", kHour);
  o.end_h = s.GetDouble("end_h", kHour);
  o.stops = GetNumberedXy(s, "stop_");
  return o;
}

std::optional<std::string> CleaningOptions::Validate() const {
  return config::Validator()
      .Check(start_h < end_h, "start_h", start_h, "must be < end_h")
      .Check(!stops.empty() && stops.size() <= 6, "stop_1", static_cast<int>(stops.size()),
             "1 to 6 cart stops stop_1, stop_2, ... are required")
      .Error();
}

LightingOptions LightingOptions::FromConfig(const config::IniSection& s) {
  LightingOptions o;
  o.sunrise_h = s.GetDouble("sunrise_h", kHour);
  o.sunset_h = s.GetDouble("sunset_h", kHour);
  o.lamps_on_h = s.GetDouble("lamps_on_h", kHour);
  o.lamps_off_h = s.GetDouble("lamps_off_h", kHour);
  o.cloudiness = s.GetDouble("cloudiness", Range::Closed(0, 1));
  return o;
}

std::optional<std::string> LightingOptions::Validate() const {
  return config::Validator()
      .Check(sunrise_h < sunset_h, "sunrise_h", sunrise_h, "must be < sunset_h")
      .Check(lamps_on_h < lamps_off_h, "lamps_on_h", lamps_on_h, "must be < lamps_off_h")
      .Error();
}

DriftOptions DriftOptions::FromConfig(const config::IniSection& s) {
  DriftOptions o;
  o.poster_period_days = static_cast<int>(s.GetInt("poster_period_days", Range::Closed(1, 3650)));
  o.poster_change_h = s.GetDouble("poster_change_h", Range::ClosedOpen(0, 24));
  o.plant_height_m = s.GetDouble("plant_height_m", Range::Closed(0.2, 2.5));
  o.plant_growth_mm_per_day = s.GetDouble("plant_growth_mm_per_day", Range::Closed(0, 100));
  o.plant_max_height_m = s.GetDouble("plant_max_height_m", Range::Closed(0.2, 2.5));
  return o;
}

std::optional<std::string> DriftOptions::Validate() const {
  return config::Validator()
      .Check(plant_height_m <= plant_max_height_m, "plant_height_m", plant_height_m,
             "must be <= plant_max_height_m")
      .Error();
}

DeliveryOptions DeliveryOptions::FromConfig(const config::IniSection& s) {
  DeliveryOptions o;
  o.day = static_cast<int>(s.GetInt("day", Range::Closed(1, 100000)));
  o.days = static_cast<int>(s.GetInt("days", Range::Closed(1, 100000)));
  o.arrive_h = s.GetDouble("arrive_h", Range::ClosedOpen(0, 24));
  o.remove_h = s.GetDouble("remove_h", Range::ClosedOpen(0, 24));
  o.xy = GetXy(s, "xy");
  o.yaw_rad = s.GetAngleDeg("yaw_deg", Range::Closed(-180, 180));
  o.size_m = s.GetDouble("size_m", Range::Closed(0.2, 1.5));
  return o;
}

std::optional<std::string> DeliveryOptions::Validate() const { return std::nullopt; }

WorldConfig ReadWorldConfig(const config::IniFile& ini) {
  WorldConfig c;
  c.source = ini.source();
  c.world = config::LoadOptions<WorldOptions>(ini.Section("world"));
  c.people = config::LoadOptions<PeopleOptions>(ini.Section("people"));
  c.meeting = config::LoadOptions<MeetingOptions>(ini.Section("meeting"));
  c.doors = config::LoadOptions<DoorOptions>(ini.Section("doors"));
  c.cleaning = config::LoadOptions<CleaningOptions>(ini.Section("cleaning"));
  c.lighting = config::LoadOptions<LightingOptions>(ini.Section("lighting"));
  c.drift = config::LoadOptions<DriftOptions>(ini.Section("drift"));
  c.delivery = config::LoadOptions<DeliveryOptions>(ini.Section("delivery"));
  c.places = ReadPlaces(ini.Section("places"));
  c.route = ReadRoute(ini.Section("route"));
  ini.ExpectAllConsumed();
  CheckAcrossSections(c);
  return c;
}

}  // namespace evermap::sim::world
