// Everything World's pimpl holds, as a plain class the world/*.cpp files can
// share (World::Impl is private to World).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "evermap/sim/scene.h"
#include "evermap/sim/world.h"
#include "world/calendar.h"
#include "world/day_plan.h"
#include "world/layout.h"
#include "world/object_registry.h"
#include "world/world_config.h"

namespace evermap::sim::world {

class WorldModel {
 public:
  // Lays out the office; ConfigError if a place or route segment is within
  // kMinClearanceM of the fixed furniture.
  explicit WorldModel(WorldConfig config);

  const WorldConfig& config() const { return config_; }
  const Calendar& calendar() const { return calendar_; }
  const ObjectRegistry& registry() const { return registry_; }
  const Layout& layout() const { return layout_; }

  Scene SceneAt(Ticks t) const;
  bool IsPresent(std::uint32_t id, Ticks t) const;
  std::vector<WorldEvent> Events(Ticks from, Ticks to) const;  // events.cpp

  // Robot radius 0.25 m plus a margin: places and route must keep this
  // distance from fixed furniture below 1.5 m.
  static constexpr double kMinClearanceM = 0.35;

 private:
  void CheckPlacesAndRoute() const;
  // Events of day `day` (0-based), unsorted, possibly outside [from, to).
  void DayEvents(std::int64_t day, std::vector<WorldEvent>& out) const;

  WorldConfig config_;
  Calendar calendar_;
  ObjectRegistry registry_;
  Layout layout_;
};

}  // namespace evermap::sim::world
