// INI -> WorldConfig. Every key is required: the world file is the one place
// that states the world, so nothing hides in code defaults.
#include "world/world_config.h"

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/option_table.h"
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

namespace {

using config::Angle;
using config::Integer;
using config::Number;
using config::OptionTable;

void ReadEpoch(const config::IniSection& s, WorldOptions& o) {
  const std::string epoch = s.GetString("epoch");
  try {
    o.epoch = ParseIsoUtc(epoch);
  } catch (const Error&) {
    config::ThrowInvalidOptions(
        s, "epoch = " + config::QuoteValue(epoch) + ": expected a date like 2026-11-02");
  }
}

void CheckEpoch(const WorldOptions& o, config::Validator& v) {
  v.Check(FloorMod(o.epoch, kTicksPerDay) == 0, "epoch", FormatIsoUtc(o.epoch),
          "must be a midnight (UTC)");
}

const OptionTable<WorldOptions>& WorldTable() {
  using O = WorldOptions;
  static const OptionTable<O> table = {
      config::Text("name", &O::name),
      Integer("seed", &O::seed, Range::NonNegative()),
      config::Custom<O>("epoch", ReadEpoch, CheckEpoch),
      Number("floor_x_m", &O::floor_x_m, Range::Closed(18, 40)),
      Number("floor_y_m", &O::floor_y_m, Range::Closed(11, 30)),
      Number("wall_height_m", &O::wall_height_m, Range::Closed(2.4, 4)),
  };
  return table;
}

const OptionTable<PeopleOptions>& PeopleTable() {
  using O = PeopleOptions;
  static const OptionTable<O> table = {
      Integer("desks_per_row", &O::desks_per_row, Range::Closed(1, 5)),
      Integer("count", &O::count, Range::Closed(0, 20)),
      Number("work_start_h", &O::work_start_h, kHour),
      Number("work_end_h", &O::work_end_h, kHour),
      Number("arrival_jitter_min", &O::arrival_jitter_min, Range::Closed(0, 120)),
      Number("lunch_start_h", &O::lunch_start_h, kHour),
      Number("lunch_end_h", &O::lunch_end_h, kHour),
      Number("lunch_jitter_min", &O::lunch_jitter_min, Range::Closed(0, 60)),
      Number("absence_probability", &O::absence_probability, Range::Closed(0, 1)),
      Number("laptop_probability", &O::laptop_probability, Range::Closed(0, 1)),
      Number("bag_probability", &O::bag_probability, Range::Closed(0, 1)),
      Number("mug_probability", &O::mug_probability, Range::Closed(0, 1)),
  };
  return table;
}

const OptionTable<MeetingOptions>& MeetingTable() {
  using O = MeetingOptions;
  static const OptionTable<O> table = {
      config::Choice("weekday", &O::weekday,
                     {{"monday", 0},
                      {"tuesday", 1},
                      {"wednesday", 2},
                      {"thursday", 3},
                      {"friday", 4},
                      {"saturday", 5},
                      {"sunday", 6}}),
      Number("start_h", &O::start_h, kHour),
      Number("end_h", &O::end_h, kHour),
      Integer("attendees", &O::attendees, Range::Closed(0, 8)),
      Integer("extra_chairs", &O::extra_chairs, Range::Closed(0, 4)),
  };
  return table;
}

const OptionTable<DoorOptions>& DoorTable() {
  using O = DoorOptions;
  static const OptionTable<O> table = {
      Number("entrance_open_h", &O::entrance_open_h, kHour),
      Number("entrance_close_h", &O::entrance_close_h, kHour),
      Number("storeroom_open_h", &O::storeroom_open_h, kHour),
      Number("storeroom_close_h", &O::storeroom_close_h, kHour),
  };
  return table;
}

const OptionTable<CleaningOptions>& CleaningTable() {
  using O = CleaningOptions;
  static const OptionTable<O> table = {
      Number("start_h", &O::start_h, kHour),
      Number("end_h", &O::end_h, kHour),
      config::Custom<O>("stop_1, stop_2, ...",
                        [](const config::IniSection& s, O& o) { o.stops = GetNumberedXy(s, "stop_"); }),
  };
  return table;
}

const OptionTable<LightingOptions>& LightingTable() {
  using O = LightingOptions;
  static const OptionTable<O> table = {
      Number("sunrise_h", &O::sunrise_h, kHour),
      Number("sunset_h", &O::sunset_h, kHour),
      Number("lamps_on_h", &O::lamps_on_h, kHour),
      Number("lamps_off_h", &O::lamps_off_h, kHour),
      Number("cloudiness", &O::cloudiness, Range::Closed(0, 1)),
  };
  return table;
}

const OptionTable<DriftOptions>& DriftTable() {
  using O = DriftOptions;
  static const OptionTable<O> table = {
      Integer("poster_period_days", &O::poster_period_days, Range::Closed(1, 3650)),
      Number("poster_change_h", &O::poster_change_h, Range::ClosedOpen(0, 24)),
      Number("plant_height_m", &O::plant_height_m, Range::Closed(0.2, 2.5)),
      Number("plant_growth_mm_per_day", &O::plant_growth_mm_per_day, Range::Closed(0, 100)),
      Number("plant_max_height_m", &O::plant_max_height_m, Range::Closed(0.2, 2.5)),
  };
  return table;
}

const OptionTable<DeliveryOptions>& DeliveryTable() {
  using O = DeliveryOptions;
  static const OptionTable<O> table = {
      Integer("day", &O::day, Range::Closed(1, 100000)),
      Integer("days", &O::days, Range::Closed(1, 100000)),
      Number("arrive_h", &O::arrive_h, Range::ClosedOpen(0, 24)),
      Number("remove_h", &O::remove_h, Range::ClosedOpen(0, 24)),
      config::Custom<O>("xy", [](const config::IniSection& s, O& o) { o.xy = GetXy(s, "xy"); }),
      Angle("yaw_deg", &O::yaw_rad, Range::Closed(-180, 180)),
      Number("size_m", &O::size_m, Range::Closed(0.2, 1.5)),
  };
  return table;
}

}  // namespace

// Every key is required (ReadRequiredOptions): see the file comment.
WorldOptions WorldOptions::FromConfig(const config::IniSection& s) {
  return config::ReadRequiredOptions(s, WorldTable());
}

std::optional<std::string> WorldOptions::Validate() const {
  return config::ValidateOptions(*this, WorldTable())
      .Check(!name.empty(), "name", name, "must not be empty")
      .Error();
}

PeopleOptions PeopleOptions::FromConfig(const config::IniSection& s) {
  return config::ReadRequiredOptions(s, PeopleTable());
}

std::optional<std::string> PeopleOptions::Validate() const {
  return config::ValidateOptions(*this, PeopleTable())
      .Check(work_start_h < work_end_h, "work_start_h", work_start_h, "must be < work_end_h")
      .Check(lunch_start_h < lunch_end_h, "lunch_start_h", lunch_start_h, "must be < lunch_end_h")
      .Check(work_start_h - arrival_jitter_min / 60.0 >= 0.5, "work_start_h", work_start_h,
             "minus arrival_jitter_min must be >= 0.5")
      .Error();
}

MeetingOptions MeetingOptions::FromConfig(const config::IniSection& s) {
  return config::ReadRequiredOptions(s, MeetingTable());
}

std::optional<std::string> MeetingOptions::Validate() const {
  return config::ValidateOptions(*this, MeetingTable())
      .Check(weekday < 5, "weekday", weekday, "must be a working day (monday..friday)")
      .Check(start_h < end_h, "start_h", start_h, "must be < end_h")
      .Check(start_h >= 0.5, "start_h", start_h, "must be >= 0.5 (chairs arrive 15 min before)")
      .Error();
}

DoorOptions DoorOptions::FromConfig(const config::IniSection& s) {
  return config::ReadRequiredOptions(s, DoorTable());
}

std::optional<std::string> DoorOptions::Validate() const {
  return config::ValidateOptions(*this, DoorTable())
      .Check(entrance_open_h < entrance_close_h, "entrance_open_h", entrance_open_h,
             "must be < entrance_close_h")
      .Check(storeroom_open_h < storeroom_close_h, "storeroom_open_h", storeroom_open_h,
             "must be < storeroom_close_h")
      .Error();
}

CleaningOptions CleaningOptions::FromConfig(const config::IniSection& s) {
  return config::ReadRequiredOptions(s, CleaningTable());
}

std::optional<std::string> CleaningOptions::Validate() const {
  return config::ValidateOptions(*this, CleaningTable())
      .Check(start_h < end_h, "start_h", start_h, "must be < end_h")
      .Check(!stops.empty() && stops.size() <= 6, "stop_1", static_cast<int>(stops.size()),
             "1 to 6 cart stops stop_1, stop_2, ... are required")
      .Error();
}

LightingOptions LightingOptions::FromConfig(const config::IniSection& s) {
  return config::ReadRequiredOptions(s, LightingTable());
}

std::optional<std::string> LightingOptions::Validate() const {
  return config::ValidateOptions(*this, LightingTable())
      .Check(sunrise_h < sunset_h, "sunrise_h", sunrise_h, "must be < sunset_h")
      .Check(lamps_on_h < lamps_off_h, "lamps_on_h", lamps_on_h, "must be < lamps_off_h")
      .Error();
}

DriftOptions DriftOptions::FromConfig(const config::IniSection& s) {
  return config::ReadRequiredOptions(s, DriftTable());
}

std::optional<std::string> DriftOptions::Validate() const {
  return config::ValidateOptions(*this, DriftTable())
      .Check(plant_height_m <= plant_max_height_m, "plant_height_m", plant_height_m,
             "must be <= plant_max_height_m")
      .Error();
}

DeliveryOptions DeliveryOptions::FromConfig(const config::IniSection& s) {
  return config::ReadRequiredOptions(s, DeliveryTable());
}

std::optional<std::string> DeliveryOptions::Validate() const {
  return config::ValidateOptions(*this, DeliveryTable()).Error();
}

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
