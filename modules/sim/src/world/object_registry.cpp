#include "world/object_registry.h"

#include <cassert>

namespace evermap::sim::world {

ObjectRegistry::ObjectRegistry() { Add("structure"); }

std::uint32_t ObjectRegistry::Add(const std::string& name, Kind kind, int index) {
  assert(!ids_.contains(name) && "object names are unique");
  const auto id = static_cast<std::uint32_t>(objects_.size());
  objects_.push_back({name, kind, index});
  names_.push_back(name);
  ids_.emplace(name, id);
  return id;
}

std::uint32_t ObjectRegistry::Find(const std::string& name) const {
  const auto it = ids_.find(name);
  return it == ids_.end() ? 0 : it->second;
}

const ObjectInfo* ObjectRegistry::Info(std::uint32_t id) const {
  return id < objects_.size() ? &objects_[id] : nullptr;
}

}  // namespace evermap::sim::world
