// The simulated office: its fixed layout, the people and objects that come
// and go, and the schedules that move them. Everything about the world at a
// time t is a deterministic function of (config, seed, t); World::SceneAt(t)
// is what the sensors see, World::Events(from, to) the ground-truth log of
// what changed.
//
// Loaded strictly from an INI world file (ini/worlds/office.ini).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "evermap/core/time.h"
#include "evermap/sim/scene.h"

namespace evermap::sim {

// A named place the patrol visits; the robot stands at (x, y) facing yaw.
struct Place {
  std::string name;
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  double yaw = 0.0;  // radians
};

// One node of the taught route loop (the paper's 10-node, ~20 m loop).
struct RouteNode {
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
};

// One ground-truth change, e.g. {t, "person_3", "arrives", "desk_3"}.
struct WorldEvent {
  Ticks time = 0;
  std::string object;  // stable object name
  std::string change;  // verb: appears, vanishes, arrives, leaves, moves, opens, closes, ...
  std::string detail;  // free text (where, to what)
  friend bool operator==(const WorldEvent&, const WorldEvent&) = default;
};

class World {
 public:
  // Reads and validates a world file; ConfigError naming file, section, key
  // and expectation on any problem.
  static World Load(const std::string& path);
  static World FromString(const std::string& text, const std::string& name);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  const std::string& name() const;
  std::uint64_t seed() const;
  // Floor extent (x_min, y_min) .. (x_max, y_max), metres.
  Eigen::Vector2d floor_min() const;
  Eigen::Vector2d floor_max() const;
  const std::vector<Place>& places() const;
  const std::vector<RouteNode>& route() const;

  // Everything present and its lighting at time t.
  Scene SceneAt(Ticks t) const;
  // Object id -> stable object name (for tests, exports and event logs).
  std::string ObjectName(std::uint32_t object_id) const;
  // Object id of a named object (0 if no such object).
  std::uint32_t ObjectId(const std::string& name) const;
  // Whether the named object is present (in the scene) at time t.
  bool IsPresent(const std::string& object, Ticks t) const;
  // Ground-truth changes with from <= time < to, sorted by time then object.
  std::vector<WorldEvent> Events(Ticks from, Ticks to) const;

  // Calendar. Day 1 is the epoch date ([world] epoch, a midnight UTC); day n
  // runs from epoch + (n - 1) days for 24 h. The office keeps UTC as its
  // local time. Days before the epoch have numbers <= 0.
  Ticks epoch() const;
  std::int64_t DayNumber(Ticks t) const;
  // The instant `hours` (0..24, whole seconds) into day `day_number`.
  Ticks TimeOnDay(std::int64_t day_number, double hours) const;
  // 0 = Monday ... 6 = Sunday.
  int Weekday(Ticks t) const;
  // Every object name; the index is the object id (0 = "structure").
  const std::vector<std::string>& object_names() const;

 private:
  struct Impl;
  explicit World(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace evermap::sim
