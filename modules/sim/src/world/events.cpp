// World::Events: the ground-truth change log, derived analytically from the
// same day plans and drift rules that SceneAt and IsPresent read, so an
// "arrives"/"appears" at t is exactly where IsPresent turns true.
#include <algorithm>
#include <cstdio>
#include <tuple>

#include "world/drift.h"
#include "world/fixtures.h"
#include "world/people.h"
#include "world/world_model.h"

namespace evermap::sim::world {

namespace {

struct Emitter {
  std::vector<WorldEvent>& out;
  void operator()(Ticks t, const std::string& object, const std::string& change,
                  const std::string& detail) const {
    out.push_back({t, object, change, detail});
  }
  void Span(const std::optional<Interval>& i, const std::string& object,
            const std::string& detail) const {
    if (!i || i->begin >= i->end) return;
    (*this)(i->begin, object, "appears", detail);
    (*this)(i->end, object, "vanishes", detail);
  }
};

std::string SeatName(const Layout& layout, const ObjectRegistry& reg, int desk, int seat) {
  if (seat < 0) return reg.names()[layout.desks[static_cast<size_t>(desk)].desk_id];
  if (seat < 4) return "meeting_seat_" + std::to_string(seat + 1);
  return reg.names()[layout.meeting_chair_ids[static_cast<size_t>(seat - 4)]];
}

}  // namespace

void WorldModel::DayEvents(std::int64_t day, std::vector<WorldEvent>& out) const {
  const Emitter emit{out};
  const DayPlan plan = PlanDay(config_, calendar_, day);
  const auto& names = registry_.names();
  for (size_t k = 0; k < plan.people.size(); ++k) {
    const PersonDay& pd = plan.people[k];
    const DeskSpot& d = layout_.desks[k];
    const std::string& person = names[d.person_id];
    const auto& segs = pd.segments;
    for (size_t i = 0; i < segs.size(); ++i) {
      const std::string seat = SeatName(layout_, registry_, static_cast<int>(k), segs[i].seat);
      const bool joined = i > 0 && segs[i - 1].when.end == segs[i].when.begin;
      emit(segs[i].when.begin, person, joined ? "moves" : "arrives", seat);
      if (i + 1 == segs.size() || segs[i + 1].when.begin != segs[i].when.end) {
        emit(segs[i].when.end, person, "leaves", seat);
      }
    }
    for (const ChairMove& m : DeskChairMoves(plan, static_cast<int>(k))) {
      emit(m.time, names[d.chair_id], "moves", m.detail);
    }
    emit.Span(pd.laptop, names[d.laptop_id], names[d.desk_id]);
    emit.Span(pd.bag, names[d.bag_id], names[d.desk_id]);
    emit.Span(pd.mug, names[d.mug_id], names[d.desk_id]);
  }
  for (std::uint32_t id : layout_.meeting_chair_ids)
    emit.Span(plan.meeting_chairs, names[id], "meeting");
  if (plan.cart) {
    const std::string& cart = names[layout_.cart_id];
    emit(plan.cart->begin, cart, "appears", "stop 1");
    for (int s = 1; s < static_cast<int>(config_.cleaning.stops.size()); ++s) {
      emit(CartStopStart(config_, *plan.cart, s), cart, "moves", "stop " + std::to_string(s + 1));
    }
    emit(plan.cart->end, cart, "vanishes", "");
  }
  const auto door = [&](const std::optional<Interval>& open, std::uint32_t id) {
    if (!open) return;
    emit(open->begin, names[id], "opens", "");
    emit(open->end, names[id], "closes", "");
  };
  door(plan.entrance_open, layout_.entrance.id);
  door(plan.storeroom_open, layout_.storeroom.id);
  for (const Interval& i : plan.lamps_on) {
    emit(i.begin, names[layout_.lamps_id], "switches_on", "");
    emit(i.end, names[layout_.lamps_id], "switches_off", "");
  }
  for (size_t k = 0; k < layout_.posters.size(); ++k) {
    const int ki = static_cast<int>(k);
    if (FloorMod(day + PosterPhase(config_, ki), config_.drift.poster_period_days) == 0) {
      const Ticks t = calendar_.At(day, config_.drift.poster_change_h);
      emit(t, names[layout_.posters[k].id], "replaced",
           "generation " + std::to_string(PosterGeneration(config_, calendar_, ki, t)));
    }
  }
  if (day >= 1 && PlantHeight(config_, day) > PlantHeight(config_, day - 1)) {
    char text[32];
    std::snprintf(text, sizeof text, "height %.3f m", PlantHeight(config_, day));
    emit(calendar_.DayStart(day), names[layout_.plant_id], "grows", text);
  }
  const Interval delivery = DeliveryInterval(config_, calendar_);
  if (calendar_.DayIndex(delivery.begin) == day)
    emit(delivery.begin, names[layout_.delivery_id], "appears", "route corridor");
  if (calendar_.DayIndex(delivery.end) == day)
    emit(delivery.end, names[layout_.delivery_id], "vanishes", "");
}

std::vector<WorldEvent> WorldModel::Events(Ticks from, Ticks to) const {
  std::vector<WorldEvent> all;
  if (to <= from) return all;
  // Start a day early: an interval of day d may end exactly at midnight.
  for (std::int64_t d = calendar_.DayIndex(from) - 1; d <= calendar_.DayIndex(to - 1); ++d) {
    DayEvents(d, all);
  }
  std::erase_if(all, [&](const WorldEvent& e) { return e.time < from || e.time >= to; });
  std::sort(all.begin(), all.end(), [](const WorldEvent& a, const WorldEvent& b) {
    return std::tie(a.time, a.object, a.change, a.detail) <
           std::tie(b.time, b.object, b.change, b.detail);
  });
  return all;
}

}  // namespace evermap::sim::world
