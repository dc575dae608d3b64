#include "soak_octree.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "evermap/core/options_file.h"
#include "evermap/core/time.h"
#include "evermap/temporal/map_builder.h"
#include "evermap/temporal/spectral_octree.h"
#include "evermap/temporal/temporal_map.h"
#include "evermap/temporal/temporal_options.h"
#include "soak_calendar.h"

namespace evermap::soak {
namespace {

using temporal::Cloud;
constexpr double kDeg = std::numbers::pi / 180.0;
const Eigen::Vector3d kRoomMin(-3.0, -2.5, 0.0), kRoomMax(3.0, 2.5, 2.5);
constexpr double kCorridorX = 5.5;

struct Box {
  Eigen::Vector3d lo, hi;
};

// Entry distance of the ray o + t d into `b`, or +inf.
double EnterBox(const Box& b, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < b.lo[a] || o[a] > b.hi[a]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double ta = (b.lo[a] - o[a]) / d[a], tb = (b.hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1 && t0 > 1e-6 ? t0 : std::numeric_limits<double>::infinity();
}

// Distance to the room's walls (or through the open door to the corridor).
double ExitRoom(const Eigen::Vector3d& o, const Eigen::Vector3d& d, bool door_open) {
  double t = std::numeric_limits<double>::infinity();
  int axis = -1;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) continue;
    const double ta = ((d[a] > 0 ? kRoomMax[a] : kRoomMin[a]) - o[a]) / d[a];
    if (ta < t) {
      t = ta;
      axis = a;
    }
  }
  if (door_open && axis == 0 && d.x() > 0) {
    const Eigen::Vector3d p = o + t * d;
    if (p.y() >= 0.3 && p.y() <= 1.3 && p.z() <= 2.1) return (kCorridorX - o.x()) / d.x();
  }
  return t;
}

struct Clutter {
  Box box;
  int last_day;
};

class LabScene {
 public:
  explicit LabScene(std::mt19937_64& rng) { cabinet_ = RandomBox(0.5, 1.0, 1.8, rng); }

  void Step(int day, std::mt19937_64& rng) {
    chairs_.clear();
    for (int i = 0; i < 3; ++i) chairs_.push_back(RandomBox(0.45, 0.45, 0.9, rng));
    if (std::bernoulli_distribution(1.0 / 45)(rng)) cabinet_ = RandomBox(0.5, 1.0, 1.8, rng);
    std::erase_if(clutter_, [&](const Clutter& c) { return c.last_day < day; });
    if (std::bernoulli_distribution(0.3)(rng)) {
      std::uniform_real_distribution<double> size(0.3, 0.6);
      const double s = size(rng);
      clutter_.push_back({RandomBox(s, s, s, rng), day + std::uniform_int_distribution<int>(1, 20)(rng) - 1});
    }
  }

  // The boxes present at an observation on `day` at `hour`.
  std::vector<Box> Boxes(int day, double hour, std::mt19937_64& rng) const {
    std::vector<Box> out = {{{1.0, -2.5, 0.0}, {2.0, -1.7, 0.75}}, cabinet_};  // desk
    out.insert(out.end(), chairs_.begin(), chairs_.end());
    for (const Clutter& c : clutter_) out.push_back(c.box);
    if (Weekday(day) && hour >= 9 && hour < 18 && std::bernoulli_distribution(0.6)(rng)) {
      out.push_back(RandomBox(0.4, 0.4, 1.7, rng));
    }
    return out;
  }
  static bool Weekday(int day) { return (4 + day) % 7 < 5; }  // day 0 = Fri 2027-01-01
  static bool DoorOpen(int day, double hour) { return Weekday(day) && hour >= 8 && hour < 19; }

 private:
  // A box standing on the floor inside the room, at least 0.8 m from the
  // place so the sensor is never inside one.
  static Box RandomBox(double sx, double sy, double sz, std::mt19937_64& rng) {
    std::uniform_real_distribution<double> x(kRoomMin.x() + sx / 2, kRoomMax.x() - sx / 2);
    std::uniform_real_distribution<double> y(kRoomMin.y() + sy / 2, kRoomMax.y() - sy / 2);
    double cx = 0, cy = 0;
    do {
      cx = x(rng);
      cy = y(rng);
    } while (std::hypot(cx, cy) < 0.8 + std::max(sx, sy));
    return {{cx - sx / 2, cy - sy / 2, 0.0}, {cx + sx / 2, cy + sy / 2, sz}};
  }
  Box cabinet_;
  std::vector<Box> chairs_;
  std::vector<Clutter> clutter_;
};

// The sensor-frame returns of the panoramic sensor at `robot` (1 m up).
Cloud Scan(const Pose2D& robot, const std::vector<Box>& boxes, bool door_open) {
  Cloud out;
  const Eigen::Vector3d o(robot.x, robot.y, 1.0);
  const double c = std::cos(robot.yaw), s = std::sin(robot.yaw);
  for (int ia = 0; ia < 180; ++ia) {
    for (int ie = 0; ie <= 16; ++ie) {
      const double a = ia * 2 * kDeg, e = (-40 + 5 * ie) * kDeg;
      const Eigen::Vector3d ds(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
      const Eigen::Vector3d dw(c * ds.x() - s * ds.y(), s * ds.x() + c * ds.y(), ds.z());
      double t = ExitRoom(o, dw, door_open);
      for (const Box& b : boxes) t = std::min(t, EnterBox(b, o, dw));
      out.push_back((t * ds).cast<float>());
    }
  }
  return out;
}

Row Measure(const temporal::TemporalMap& map, const std::string& evtm, int day, int last_day, int every) {
  Row r;
  r.part = "octree";
  r.day = day;
  r.month = MonthOfRow(day, last_day, every);
  const ProcessMemory mem = ReadProcessMemory();
  const temporal::PlaceMap& p = map.places.at(0);
  r.values.emplace_back("rss_kib", static_cast<double>(mem.rss_kib));
  r.values.emplace_back("hwm_kib", static_cast<double>(mem.hwm_kib));
  r.values.emplace_back("evtm_bytes", static_cast<double>(DiskBytes(evtm)));
  r.values.emplace_back("cells", static_cast<double>(p.cell_count()));
  r.values.emplace_back("dynamic_cells", static_cast<double>(p.cells().dynamic_count()));
  r.values.emplace_back("components", static_cast<double>(p.cells().component_count()));
  r.values.emplace_back("octree_nodes", static_cast<double>(p.tree().size()));
  r.values.emplace_back("octree_bytes", static_cast<double>(p.OctreeBytes()));
  r.values.emplace_back("spectral_bytes", static_cast<double>(p.SpectralBytes()));
  r.values.emplace_back("frames", static_cast<double>(p.stats().frames));
  r.values.emplace_back("registered", static_cast<double>(p.stats().registered));
  // Cell samples seen so far (the builder streams them into the cell
  // models and keeps none beyond its reorder window, place_map.h).
  r.values.emplace_back("timeline_samples", static_cast<double>(p.stats().samples));
  return r;
}

}  // namespace

void RunOctreeSoak(const OctreeSoakOptions& options, const std::function<void(const Row&)>& emit) {
  temporal::OctreeOptions octree;
  temporal::RegistrationOptions registration;
  temporal::LocalisationOptions localisation;
  config::OptionsFile(options.temporal_ini)
      .Read("temporal_octree", octree)
      .Read("temporal_registration", registration)
      .Read("temporal_localisation", localisation)
      .Finish();
  std::mt19937_64 rng(options.seed + 1);
  temporal::TemporalMapBuilder builder({{"lab", {0.0, 0.0, 0.0}}}, octree, registration);
  LabScene scene(rng);
  const std::string evtm = (std::filesystem::path(options.dir) / "soak.evtm").string();
  const Ticks t0 = ParseIsoUtc("2027-01-01T00:00");
  std::uniform_real_distribution<double> jitter_h(-1.0 / 3, 1.0 / 3), place(-0.2, 0.2), yaw(-M_PI, M_PI);
  std::normal_distribution<double> odo_xy(0.0, 0.05), odo_yaw(0.0, 2 * kDeg);
  for (int day = 1; day <= options.days; ++day) {
    scene.Step(day, rng);
    for (double hour : {7.5, 12.0, 16.5, 21.0}) {
      const double h = hour + jitter_h(rng);
      const Pose2D truth{place(rng), place(rng), yaw(rng)};
      temporal::RangeFrame f;
      f.stamp = t0 + static_cast<Ticks>(day) * 86'400 * kTicksPerSecond + SecondsToTicks(h * 3600.0);
      f.sensor_label = "SOAK";
      f.sensor_on_robot = Eigen::Translation3d(0.0, 0.0, 1.0);
      f.points_sensor = Scan(truth, scene.Boxes(day, h, rng), LabScene::DoorOpen(day, h));
      f.odometry = Pose2D{truth.x + odo_xy(rng), truth.y + odo_xy(rng), truth.yaw + odo_yaw(rng)};
      builder.Add(f);
    }
    if (MonthOfRow(day, options.days, options.every) != 0) {
      // The product fits once per build; a monthly rebuild of everything so far.
      temporal::SaveTemporalMap(builder.Finish(), evtm);
      const temporal::TemporalMap loaded = temporal::LoadTemporalMap(evtm);
      Row row = Measure(loaded, evtm, day, options.days, options.every);
      // What the builder holds for the models (streamed sums, keys, reorder window).
      row.values.emplace_back("builder_bytes", static_cast<double>(builder.places()[0].MemoryBytes()));
      emit(row);
    }
  }
}

}  // namespace evermap::soak
