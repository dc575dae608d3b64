// World: loading (strict INI -> WorldConfig -> WorldModel) and the public
// accessors; the work is done in world_model.cpp, events.cpp and friends.
#include "evermap/sim/world.h"

#include <utility>

#include "evermap/core/ini.h"
#include "world/world_model.h"

namespace evermap::sim {

struct World::Impl {
  explicit Impl(world::WorldConfig config) : model(std::move(config)) {}
  world::WorldModel model;
};

World::World(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

World World::Load(const std::string& path) {
  const config::IniFile ini = config::IniFile::Load(path);
  return World(std::make_unique<Impl>(world::ReadWorldConfig(ini)));
}

World World::FromString(const std::string& text, const std::string& name) {
  const config::IniFile ini = config::IniFile::FromString(text, name);
  return World(std::make_unique<Impl>(world::ReadWorldConfig(ini)));
}

const std::string& World::name() const { return impl_->model.config().world.name; }
std::uint64_t World::seed() const { return impl_->model.config().world.seed; }
Eigen::Vector2d World::floor_min() const { return Eigen::Vector2d::Zero(); }
Eigen::Vector2d World::floor_max() const {
  const auto& w = impl_->model.config().world;
  return {w.floor_x_m, w.floor_y_m};
}
const std::vector<Place>& World::places() const { return impl_->model.config().places; }
const std::vector<RouteNode>& World::route() const { return impl_->model.config().route; }

Scene World::SceneAt(Ticks t) const { return impl_->model.SceneAt(t); }

std::string World::ObjectName(std::uint32_t object_id) const {
  const auto& names = impl_->model.registry().names();
  return object_id < names.size() ? names[object_id] : std::string();
}

std::uint32_t World::ObjectId(const std::string& name) const {
  return impl_->model.registry().Find(name);
}

bool World::IsPresent(const std::string& object, Ticks t) const {
  const std::uint32_t id = impl_->model.registry().Find(object);
  return (id != 0 || object == "structure") && impl_->model.IsPresent(id, t);
}

std::vector<WorldEvent> World::Events(Ticks from, Ticks to) const {
  return impl_->model.Events(from, to);
}

Ticks World::epoch() const { return impl_->model.calendar().epoch(); }
std::int64_t World::DayNumber(Ticks t) const { return impl_->model.calendar().DayIndex(t) + 1; }
Ticks World::TimeOnDay(std::int64_t day_number, double hours) const {
  return impl_->model.calendar().At(day_number - 1, hours);
}
int World::Weekday(Ticks t) const {
  const auto& cal = impl_->model.calendar();
  return cal.Weekday(cal.DayIndex(t));
}
const std::vector<std::string>& World::object_names() const {
  return impl_->model.registry().names();
}

}  // namespace evermap::sim
