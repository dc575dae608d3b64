// Patrol recordings: every patrol period the robot visits each place in
// turn and records there. The drive between places is not simulated; each
// visit's odometry carries the error of driving from the previous place.
// Visits are independent, so they are rendered on several threads in
// batches and written in time order.
#include <cmath>
#include <exception>
#include <future>
#include <mutex>
#include <numbers>
#include <random>
#include <thread>
#include <vector>

#include "environment_sensors.h"
#include "evermap/sim/footprint.h"
#include "evermap/sim/range_sensors.h"
#include "observation_builder.h"
#include "record_internal.h"

namespace evermap::sim::detail {
namespace {

struct Visit {
  Ticks time = 0;
  size_t place = 0;
  std::uint64_t seed = 0;
};

struct VisitRecord {
  Pose2 pose = Pose2::Zero();
  Pose2 odometry = Pose2::Zero();
  mrpt::obs::CObservationImage::Ptr panorama;
  mrpt::obs::CObservation3DRangeScan::Ptr rgbd;
  std::vector<double> sonar;
};

// Where the robot stands on this visit: the place plus a random offset,
// pulled back towards the place centre if it would overlap something.
Pose2 StandingPose(const Place& place, const std::vector<Obstacle2D>& obstacles, double radius_m,
                   const RecordOptions& options, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double r = options.patrol_offset_m * std::sqrt(unit(rng));
  const double a = 2 * std::numbers::pi * unit(rng);
  const double dyaw = options.patrol_offset_rad * (2 * unit(rng) - 1);
  for (double scale = 1.0; scale > 0.05; scale *= 0.5) {
    const Eigen::Vector2d xy = place.xy + scale * r * Eigen::Vector2d(std::cos(a), std::sin(a));
    if (!FirstOverlap(obstacles, xy, radius_m)) return {xy.x(), xy.y(), place.yaw + dyaw};
  }
  return {place.xy.x(), place.xy.y(), place.yaw + dyaw};
}

VisitRecord RenderVisit(const World& world, const RigOptions& rig, const RecordOptions& options,
                        const Visit& visit, const Place& previous) {
  const Scene scene = world.SceneAt(visit.time);
  const Renderer renderer(scene);
  std::mt19937_64 rng(visit.seed);
  const Place& place = world.places()[visit.place];
  VisitRecord out;
  out.pose = StandingPose(place, Footprint(scene, 0.02, rig.robot.height_m), rig.robot.radius_m, options, rng);
  OdometryNoise noise(rig.odometry, MixSeed(visit.seed, 7));
  const double leg_m = (place.xy - previous.xy).norm();
  out.odometry = Compose(out.pose, noise.SampleError(leg_m, std::numbers::pi / 2));
  out.sonar = SenseSonar(renderer, out.pose, rig.sonar, rng);
  out.panorama = RenderPanoramaObservation(renderer, out.pose, visit.time, rig.panorama);
  out.rgbd = RenderRgbdObservation(renderer, out.pose, visit.time, rig.rgbd, rng);
  return out;
}

}  // namespace

void RecordPatrol(const World& world, const RigOptions& rig, const RecordOptions& options,
                  const RecordRequest& request, CountingSink& sink, RecordSummary& summary,
                  const std::function<void(double)>& progress) {
  const size_t places = world.places().size();
  const Ticks period = static_cast<Ticks>(options.patrol_period_min) * 60 * kTicksPerSecond;
  const int slots_per_day = 1440 / options.patrol_period_min;
  std::vector<Visit> visits;
  visits.reserve(static_cast<size_t>(request.days) * slots_per_day * places);
  for (int day = 0; day < request.days; ++day) {
    for (int slot = 0; slot < slots_per_day; ++slot) {
      for (size_t p = 0; p < places; ++p) {
        const Ticks t = request.start + day * kTicksPerDay + slot * period +
                        static_cast<Ticks>(p) * period / static_cast<Ticks>(places);
        visits.push_back({t, p, MixSeed(options.seed, 11, visits.size())});
      }
    }
  }

  // Batch k + 1 is rendered on `threads` worker threads while this thread
  // hands batch k to the sink, so a consumer that does real work (feature
  // extraction, ICP) overlaps the rendering instead of alternating with it.
  const size_t threads = static_cast<size_t>(options.threads);
  const size_t batch = 16 * threads;
  auto render_batch = [&](size_t begin, std::vector<VisitRecord>& out) {
    const size_t end = std::min(visits.size(), begin + batch);
    std::mutex error_mutex;
    std::exception_ptr error;
    auto work = [&](size_t worker) {
      try {
        for (size_t i = begin + worker; i < end; i += threads) {
          const Place& previous = world.places()[(visits[i].place + places - 1) % places];
          out[i - begin] = RenderVisit(world, rig, options, visits[i], previous);
        }
      } catch (...) {
        const std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    };
    {
      std::vector<std::jthread> pool;
      for (size_t w = 0; w < threads; ++w) pool.emplace_back(work, w);
    }  // joins
    if (error) std::rethrow_exception(error);
  };
  std::vector<VisitRecord> current(batch), ahead(batch);
  if (!visits.empty()) render_batch(0, current);
  for (size_t begin = 0; begin < visits.size(); begin += batch) {
    const size_t end = std::min(visits.size(), begin + batch);
    std::future<void> next;
    if (end < visits.size()) next = std::async(std::launch::async, [&, end] { render_batch(end, ahead); });
    for (size_t i = begin; i < end; ++i) {
      const Visit& v = visits[i];
      VisitRecord& r = current[i - begin];
      sink.Add(*MakeGroundTruth(r.pose, v.time));
      sink.Add(*MakePlaceLabel(world.places()[v.place].name, v.time));
      sink.Add(*MakeOdometry(r.odometry, 0.0, 0.0, v.time, rig.odometry.label));
      sink.Add(*MakeSonar(r.sonar, v.time, rig.sonar));
      sink.Add(*r.panorama);
      sink.Add(*r.rgbd);
      r = VisitRecord{};
      ++summary.runs;
    }
    if (next.valid()) next.get();  // rethrows a rendering error
    std::swap(current, ahead);
    if (progress) progress(static_cast<double>(end) / visits.size());
  }
}

}  // namespace evermap::sim::detail
