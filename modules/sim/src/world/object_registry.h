// Stable object ids and names. Id 0 is the building structure; every other
// object gets the next id in the order the layout creates it, so ids depend
// only on the world file.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace evermap::sim::world {

// What kind of schedule an object follows (see day_plan.h).
enum class Kind : std::uint8_t {
  kStatic,  // never changes
  kPerson,  // person_k: desk k, lunch, meeting
  kChair,   // chair_k: moved by person k, pushed in by the cleaners
  kLaptop,  // laptop_k, bag_k, mug_k: come and go with person k
  kBag,
  kMug,
  kMeetingChair,  // meeting_chair_k: brought in for the weekly meeting
  kCart,          // cleaning_cart
  kDelivery,      // box_delivery
  kDoor,          // door_entrance (index 0), door_storeroom (index 1)
  kPoster,        // poster_k: replaced every few weeks
  kPlant,         // plant_1: grows
  kLamps,         // the ceiling lamp fixtures
};

struct ObjectInfo {
  std::string name;
  Kind kind = Kind::kStatic;
  int index = 0;  // 0-based index within its kind (person_3 -> 2)
};

class ObjectRegistry {
 public:
  ObjectRegistry();
  std::uint32_t Add(const std::string& name, Kind kind = Kind::kStatic, int index = 0);
  // 0 if unknown.
  std::uint32_t Find(const std::string& name) const;
  // nullptr if id is out of range.
  const ObjectInfo* Info(std::uint32_t id) const;
  const std::vector<ObjectInfo>& objects() const { return objects_; }
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::vector<ObjectInfo> objects_;
  std::vector<std::string> names_;
  std::unordered_map<std::string, std::uint32_t> ids_;
};

}  // namespace evermap::sim::world
