// A navigation run's observations kept in memory as they are recorded, then
// replayed as an observation source (the nightly update reads the day's run
// through map::ReadKeyframes like any rawlog), and optionally also written
// to a rawlog as they arrive. Private to the eval module.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <mrpt/obs/CObservation.h>

#include "evermap/io/observation_source.h"
#include "evermap/io/rawlog_writer.h"
#include "evermap/sim/recorder.h"

namespace evermap::eval::detail {

class RunCapture final : public sim::ObservationSink, public io::ObservationSource {
 public:
  // `rawlog` (may be empty): also write every observation there. With
  // `keep` false the observations are only written, not kept (the source
  // then replays nothing).
  RunCapture(std::string name, const std::string& rawlog, bool keep = true);
  void Add(const mrpt::obs::CObservation& observation) override;
  std::string Name() const override { return name_; }
  // Closes the rawlog (if any) atomically.
  void Commit();

 protected:
  void Produce(Emitter& out) override;

 private:
  std::string name_;
  std::vector<mrpt::obs::CObservation::Ptr> observations_;
  std::unique_ptr<io::RawlogWriter> writer_;
  bool keep_;
};

}  // namespace evermap::eval::detail
