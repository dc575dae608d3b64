#include "evermap/sim/recorder.h"

#include <mrpt/img/CImage.h>

#include "evermap/core/error.h"
#include "evermap/core/options.h"
#include "record_internal.h"

namespace evermap::sim {
namespace detail {

std::uint64_t MixSeed(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  auto step = [](std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  return step(step(step(seed) ^ a) ^ b);
}

}  // namespace detail

RecordSummary Record(const World& world, const RigOptions& rig, const RecordOptions& options,
                     const RecordRequest& request, ObservationSink& sink,
                     const std::function<void(double)>& progress) {
  config::ThrowIfInvalid(options, "record options");
  if (request.days < 1 || request.days > kMaxRecordDays) {
    throw UsageError("--days " + std::to_string(request.days) + ": expected 1.." + std::to_string(kMaxRecordDays));
  }
  if (request.scenario == Scenario::kTeach && request.days != 1) {
    throw UsageError("the teach scenario records one run; --days applies to route and patrol");
  }
  if (world.route().size() < 2) throw ConfigError(world.name() + ": the route needs at least 2 nodes");
  // MRPT serialises colour images raw unless told otherwise; JPEG keeps
  // panoramas at ~100 kB. These are MRPT's process-wide switches.
  mrpt::img::CImage::DISABLE_JPEG_COMPRESSION(false);
  mrpt::img::CImage::SERIALIZATION_JPEG_QUALITY(rig.panorama.jpeg_quality);

  RecordSummary summary;
  detail::CountingSink counting(sink, summary);
  if (request.scenario == Scenario::kPatrol) {
    detail::RecordPatrol(world, rig, options, request, counting, summary, progress);
  } else {
    detail::RecordDrives(world, rig, options, request, counting, summary, progress);
  }
  if (progress) progress(1.0);
  return summary;
}

}  // namespace evermap::sim
