// The simulated robot's panoramic camera as a navigation input
// (io::PanoramaSource): an equirectangular panorama rendered at the robot's
// TRUE pose (where the camera physically is) on MRPT's simulated clock, one
// every `period_s` of simulated time. A frame is captured when Latest() is
// called at or after its due time, so a controller that polls faster than
// the camera sees the camera's rate, and one that polls slower sees fewer
// frames, as with a real camera driver. The image is built exactly as the
// recorders build it (same JPEG-ready CObservationImage, same label), so a
// recorded navigation run reads back like any other simulator rawlog.
#pragma once

#include <functional>
#include <optional>

#include "evermap/io/panorama_source.h"
#include "evermap/sim/rig_options.h"

namespace evermap::sim {

class Environment;
class SimNavInterface;

class SimPanoramaSource : public io::PanoramaSource {
 public:
  // `robot` and `environment` must outlive the source. `period_s` > 0.
  // `on_capture` (may be empty) is called with every new frame, e.g. to
  // record it.
  SimPanoramaSource(const SimNavInterface& robot, Environment& environment, PanoramaOptions options,
                    double period_s,
                    std::function<void(const mrpt::obs::CObservationImage&)> on_capture = {});

  std::optional<io::Panorama> Latest() override;
  uint64_t captured() const { return sequence_; }

 private:
  const SimNavInterface& robot_;
  Environment& environment_;
  PanoramaOptions options_;
  Ticks period_;
  std::function<void(const mrpt::obs::CObservationImage&)> on_capture_;
  std::optional<io::Panorama> latest_;
  Ticks next_due_ = 0;
  uint64_t sequence_ = 0;
};

}  // namespace evermap::sim
