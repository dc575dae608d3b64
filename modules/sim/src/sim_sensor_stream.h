// A recorder scenario (recorder.h) paced to a shared simulation's clock, for
// CEvermapSimSensor: Record() runs on a background thread into a sink that
// keeps the selected observations and waits while they are more than one
// wall second ahead of the clock (or 256 are queued), so memory stays
// bounded and rendering runs ahead of the consumer by about a second.
// Private to the sim module.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <mrpt/obs/CObservation.h>

#include "evermap/sim/recorder.h"
#include "evermap/sim/shared_simulation.h"

namespace evermap::sim::detail {

class PacedRecording {
 public:
  using Keep = std::function<bool(const mrpt::obs::CObservation&)>;

  // Starts recording `request` in `simulation`'s world. `keep` selects
  // what is queued (the others are dropped as they come).
  PacedRecording(std::shared_ptr<SharedSimulation> simulation, RigOptions rig, RecordOptions record,
                 RecordRequest request, Keep keep);
  // Stops the recorder at its next observation and joins it.
  ~PacedRecording();
  PacedRecording(const PacedRecording&) = delete;
  PacedRecording& operator=(const PacedRecording&) = delete;

  // The queued observations stamped at or before `now`, in stream order.
  std::vector<mrpt::obs::CObservation::Ptr> TakeDue(Ticks now);
  // True once the recorder has returned (or failed) and the queue is empty.
  bool finished() const;
  // The recorder's error message, if it failed.
  std::optional<std::string> error() const;
  std::uint64_t delivered() const;

 private:
  class Sink;
  void Run();

  std::shared_ptr<SharedSimulation> simulation_;
  RigOptions rig_;
  RecordOptions record_;
  RecordRequest request_;
  Keep keep_;
  Ticks lookahead_;

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<mrpt::obs::CObservation::Ptr> queue_;
  bool stop_ = false;
  bool done_ = false;
  std::optional<std::string> error_;
  std::uint64_t delivered_ = 0;
  std::thread thread_;  // last: starts after everything above exists
};

}  // namespace evermap::sim::detail
