#include "evermap/sim/sim_panorama_source.h"

#include <stdexcept>
#include <utility>

#include "environment_sensors.h"
#include "evermap/sim/environment.h"
#include "evermap/sim/nav_interface.h"

namespace evermap::sim {

SimPanoramaSource::SimPanoramaSource(const SimNavInterface& robot, Environment& environment,
                                     PanoramaOptions options, double period_s,
                                     std::function<void(const mrpt::obs::CObservationImage&)> on_capture)
    : robot_(robot),
      environment_(environment),
      options_(std::move(options)),
      period_(SecondsToTicks(period_s)),
      on_capture_(std::move(on_capture)) {
  if (!(period_s > 0) || period_ <= 0) throw std::invalid_argument("SimPanoramaSource: period_s must be > 0");
}

std::optional<io::Panorama> SimPanoramaSource::Latest() {
  const Ticks now = robot_.now();
  if (latest_ && now < next_due_) return latest_;
  auto image = detail::RenderPanoramaObservation(environment_.RendererAt(now), robot_.true_pose(), now, options_);
  if (on_capture_) on_capture_(*image);
  latest_ = io::Panorama{std::move(image), now, ++sequence_};
  // The next frame is due one period after this one was due (not after it
  // was polled), so the camera keeps its rate.
  next_due_ = next_due_ == 0 ? now + period_ : next_due_ + period_;
  if (next_due_ <= now) next_due_ = now + period_;
  return latest_;
}

}  // namespace evermap::sim
