// The camera of a robot that navigates: "the latest panorama", as a
// closed-loop controller asks for it (architecture.md, data flow
// "navigate"). Unlike ObservationSource, which streams a whole run in order,
// a PanoramaSource is polled at the control rate and answers with the most
// recent image it has; a controller that is slower than the camera simply
// never sees the frames in between, as on a real robot.
//
// The simulator implements it (sim/sim_panorama_source.h: rendered at the
// robot's true pose at the rig's rate, on MRPT's simulated clock); live
// operation adds a hardware implementation over mrpt::hwdrivers. The image is
// a CObservationImage holding an equirectangular panorama, stamped with the
// capture time on the robot's clock (mrpt::Clock).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "evermap/core/time.h"

namespace mrpt::obs {
class CObservationImage;
}

namespace evermap::io {

struct Panorama {
  std::shared_ptr<const mrpt::obs::CObservationImage> image;  // never null
  Ticks stamp = 0;        // capture time (= image->timestamp)
  uint64_t sequence = 0;  // 1, 2, ... per captured image; equal = the same image
};

class PanoramaSource {
 public:
  virtual ~PanoramaSource() = default;
  // The most recent panorama, or nullopt before the first one. Asking twice
  // without a new capture returns the same sequence number.
  virtual std::optional<Panorama> Latest() = 0;
};

}  // namespace evermap::io
