// Pieces shared by the drive (teach, route) and patrol recorders.
#pragma once

#include <cstdint>
#include <functional>

#include <mrpt/obs/CObservation.h>

#include "evermap/sim/recorder.h"

namespace evermap::sim::detail {

inline constexpr Ticks kTicksPerDay = 86400 * kTicksPerSecond;

// Counts and forwards observations.
class CountingSink final : public ObservationSink {
 public:
  CountingSink(ObservationSink& sink, RecordSummary& summary) : sink_(sink), summary_(summary) {}
  void Add(const mrpt::obs::CObservation& obs) override {
    sink_.Add(obs);
    ++summary_.observations;
    ++summary_.observations_by_label[obs.sensorLabel];
    const Ticks t = obs.timestamp.time_since_epoch().count();
    if (summary_.first == 0 || t < summary_.first) summary_.first = t;
    summary_.last = std::max(summary_.last, t);
  }

 private:
  ObservationSink& sink_;
  RecordSummary& summary_;
};

// A 64-bit mix of a few integers (splitmix64 steps), to derive independent
// per-run / per-visit seeds from the configured seed.
std::uint64_t MixSeed(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0);

void RecordDrives(const World& world, const RigOptions& rig, const RecordOptions& options,
                  const RecordRequest& request, CountingSink& sink, RecordSummary& summary,
                  const std::function<void(double)>& progress);

void RecordPatrol(const World& world, const RigOptions& rig, const RecordOptions& options,
                  const RecordRequest& request, CountingSink& sink, RecordSummary& summary,
                  const std::function<void(double)>& progress);

}  // namespace evermap::sim::detail
