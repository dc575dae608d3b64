#include "world/drift.h"

#include <algorithm>

#include "world/hashing.h"

namespace evermap::sim::world {

int PosterPhase(const WorldConfig& c, int k) {
  return static_cast<int>(Hash(c.world.seed, Purpose::kPosterPhase, {k}) %
                          static_cast<std::uint64_t>(c.drift.poster_period_days));
}

std::int64_t PosterGeneration(const WorldConfig& c, const Calendar& cal, int k, Ticks t) {
  const std::int64_t d = cal.DayIndex(t - HoursToTicks(c.drift.poster_change_h));
  return FloorDiv(d + PosterPhase(c, k), c.drift.poster_period_days);
}

double PlantHeight(const WorldConfig& c, std::int64_t day) {
  const double grown =
      c.drift.plant_growth_mm_per_day * 1e-3 * static_cast<double>(std::max<std::int64_t>(0, day));
  return std::min(c.drift.plant_max_height_m, c.drift.plant_height_m + grown);
}

Interval DeliveryInterval(const WorldConfig& c, const Calendar& cal) {
  const std::int64_t first = c.delivery.day - 1;
  return {cal.At(first, c.delivery.arrive_h), cal.At(first + c.delivery.days, c.delivery.remove_h)};
}

void AddDriftingObjects(std::vector<Box>& out, const WorldConfig& c, const Calendar& cal,
                        const Layout& layout, Ticks t) {
  const std::uint64_t seed = c.world.seed;
  for (size_t k = 0; k < layout.posters.size(); ++k) {
    const PosterSlot& s = layout.posters[k];
    const int ki = static_cast<int>(k);
    const std::uint64_t h = Hash(seed, Purpose::kPosterLook, {ki, PosterGeneration(c, cal, ki, t)});
    const auto u = [h](int i) {
      return static_cast<float>(Unit(Mix64(h + static_cast<std::uint64_t>(i))));
    };
    out.push_back(
        LocalBox({s.centre.x(), s.centre.y(), s.normal_yaw}, {0, 0, s.centre.z()},
                 {0.005, s.half_width, s.half_height},
                 Mat(Texture::kPoster, 0.3f + 0.7f * u(1), 0.3f + 0.7f * u(2), 0.3f + 0.7f * u(3),
                     static_cast<std::uint32_t>(h >> 32), 0.05f + 0.1f * u(4)),
                 s.id));
  }
  AddPlant(out, layout.plant_xy, PlantHeight(c, cal.DayIndex(t)),
           static_cast<std::uint32_t>(Hash(seed, Purpose::kLayout, {-4})), layout.plant_id);
  if (DeliveryInterval(c, cal).Contains(t)) {
    const double half = c.delivery.size_m / 2;
    const Pose2 f{c.delivery.xy.x(), c.delivery.xy.y(), c.delivery.yaw_rad};
    out.push_back(
        LocalBox(f, {0, 0, half}, {half, half * 0.8, half},
                 Mat(Texture::kCardboard, 0.7f, 0.52f, 0.33f,
                     static_cast<std::uint32_t>(Hash(seed, Purpose::kLayout, {-5})), 0.2f),
                 layout.delivery_id));
  }
}

}  // namespace evermap::sim::world
