// Live sensors as a navigation camera (panorama_source.h): a LiveSource
// (live_source.h) runs on a background thread and the latest
// CObservationImage with the configured sensor label is kept for Latest(),
// so a control loop polls "the newest panorama" at its own rate while every
// observation is still recorded as rawlog-grabber records it.
//
//  - The constructor builds the LiveSource (ConfigError / IoError as there:
//    bad drivers, an existing recording). Nothing runs until Start().
//  - Start() runs LiveSource::Run on its own thread. Each image of `label`
//    is deep-copied (the source's pointer is only valid during its visit;
//    an image the driver stored externally is loaded from the recording's
//    images folder into memory) and becomes Latest(), with sequence numbers
//    1, 2, ... . An external image that cannot be loaded is skipped and
//    counted (unreadable()). Other observations (odometry, range sensors)
//    are only recorded.
//  - Stop() (also the destructor) asks the LiveSource to stop (the caller's
//    own stop_requested is still honoured as well), waits until Run() has
//    returned, i.e. the sensors are closed and the recording is complete.
//    Idempotent.
//  - finished() turns true when Run() has returned by itself too: every
//    sensor ended, or it failed; failure() then holds the error's message
//    (a recording write failure, a driver configuration problem), and
//    source().stats() / Sensors() describe the run.
// Latest(), finished(), failure(), panoramas(), unreadable() may be called
// from any thread.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "evermap/io/live_config.h"
#include "evermap/io/live_source.h"
#include "evermap/io/panorama_source.h"

namespace evermap::io {

class LivePanoramaSource final : public PanoramaSource {
 public:
  LivePanoramaSource(LiveConfig config, LiveSourceOptions options, std::string label);
  ~LivePanoramaSource() override;
  LivePanoramaSource(const LivePanoramaSource&) = delete;
  LivePanoramaSource& operator=(const LivePanoramaSource&) = delete;

  // Once (std::logic_error otherwise).
  void Start();
  void Stop();

  std::optional<Panorama> Latest() override;

  bool finished() const { return finished_.load(); }
  std::optional<std::string> failure() const;
  uint64_t panoramas() const { return panoramas_.load(); }  // images of the label received
  uint64_t unreadable() const { return unreadable_.load(); }
  const std::string& label() const { return label_; }
  // The recording and, once finished(), its stats and the sensors' ends.
  const LiveSource& source() const { return *source_; }

 private:
  void RunSource();

  // Declared before source_: the source's stop_requested reads stop_.
  std::atomic<bool> stop_{false};
  std::atomic<bool> finished_{false};
  std::atomic<uint64_t> panoramas_{0};
  std::atomic<uint64_t> unreadable_{0};
  mutable std::mutex mutex_;
  std::optional<Panorama> latest_;      // guarded by mutex_
  std::optional<std::string> failure_;  // guarded by mutex_
  std::string label_;
  std::unique_ptr<LiveSource> source_;
  std::thread thread_;
  bool started_ = false;
};

}  // namespace evermap::io
