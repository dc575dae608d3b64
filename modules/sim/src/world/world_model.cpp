#include "world/world_model.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "evermap/core/options.h"
#include "world/drift.h"
#include "world/fixtures.h"
#include "world/people.h"

namespace evermap::sim::world {

namespace {

// Nearest fixed furniture box (in the robot's height band) to p.
std::pair<double, std::uint32_t> Nearest(const std::vector<Box>& boxes, const Eigen::Vector2d& p) {
  std::pair<double, std::uint32_t> best{1e9, 0};
  for (const Box& b : boxes) {
    if (!SpansHeight(b, 0.05, 1.5)) continue;
    const double d = FootprintDistance(b, p);
    if (d < best.first) best = {d, b.object_id};
  }
  return best;
}

}  // namespace

WorldModel::WorldModel(WorldConfig config)
    : config_(std::move(config)), calendar_(config_.world.epoch) {
  layout_ = BuildLayout(config_, registry_);
  CheckPlacesAndRoute();
}

void WorldModel::CheckPlacesAndRoute() const {
  const auto fail = [this](const std::string& where, const std::string& what, double d,
                           std::uint32_t id) {
    config::ThrowInvalidOptions(config_.source + " [" + where + "]",
                                what + " is " + config::FormatNumber(std::round(d * 100) / 100) +
                                    " m from " + registry_.names()[id] + ": must keep " +
                                    config::FormatNumber(kMinClearanceM) + " m from furniture");
  };
  // Structure (walls) counts too: it is object 0 but still in the way.
  for (const Place& p : config_.places) {
    const auto [d, id] = Nearest(layout_.static_boxes, p.xy);
    if (d < kMinClearanceM) fail("places", p.name + "_xy", d, id);
  }
  const auto& r = config_.route;
  for (size_t i = 0; i < r.size(); ++i) {
    const Eigen::Vector2d a = r[i].xy, b = r[(i + 1) % r.size()].xy;
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.05)));
    for (int s = 0; s <= n; ++s) {
      const auto [d, id] =
          Nearest(layout_.static_boxes, a + (b - a) * (static_cast<double>(s) / n));
      if (d < kMinClearanceM) {
        fail("route",
             "segment node_" + std::to_string(i + 1) + " -> node_" +
                 std::to_string((i + 1) % r.size() + 1),
             d, id);
      }
    }
  }
}

Scene WorldModel::SceneAt(Ticks t) const {
  Scene scene;
  const DayPlan plan = PlanDay(config_, calendar_, calendar_.DayIndex(t));
  scene.boxes.reserve(layout_.static_boxes.size() + 256);
  scene.boxes = layout_.static_boxes;
  AddDoors(scene.boxes, layout_, plan, t);
  AddPeopleAndChairs(scene.boxes, layout_, plan, config_.world.seed, t);
  AddCart(scene.boxes, config_, layout_, plan, t);
  AddDriftingObjects(scene.boxes, config_, calendar_, layout_, t);
  scene.lighting = LightingAt(config_, calendar_, layout_, plan, t);
  return scene;
}

bool WorldModel::IsPresent(std::uint32_t id, Ticks t) const {
  const ObjectInfo* info = registry_.Info(id);
  if (info == nullptr) return false;
  const auto in = [t](const std::optional<Interval>& i) { return i && i->Contains(t); };
  switch (info->kind) {
    case Kind::kPerson:
    case Kind::kLaptop:
    case Kind::kBag:
    case Kind::kMug:
    case Kind::kMeetingChair:
    case Kind::kCart:
      break;
    case Kind::kDelivery:
      return DeliveryInterval(config_, calendar_).Contains(t);
    default:
      return true;  // always there, though it may move or change
  }
  const DayPlan plan = PlanDay(config_, calendar_, calendar_.DayIndex(t));
  if (info->kind == Kind::kMeetingChair) return in(plan.meeting_chairs);
  if (info->kind == Kind::kCart) return in(plan.cart);
  const PersonDay& pd = plan.people[static_cast<size_t>(info->index)];
  if (info->kind == Kind::kPerson) return pd.Present(t);
  if (info->kind == Kind::kLaptop) return in(pd.laptop);
  if (info->kind == Kind::kBag) return in(pd.bag);
  return in(pd.mug);
}

}  // namespace evermap::sim::world
