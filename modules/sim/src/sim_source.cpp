#include "evermap/sim/sim_source.h"

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/serialization/CArchive.h>

namespace evermap::sim {
namespace {

const char* ScenarioName(Scenario s) {
  switch (s) {
    case Scenario::kTeach: return "teach";
    case Scenario::kRoute: return "route";
    case Scenario::kPatrol: break;
  }
  return "patrol";
}

}  // namespace

SimulatorSource::SimulatorSource(const World& world, RigOptions rig, RecordOptions options,
                                 RecordRequest request, std::function<void(double)> progress, Fidelity fidelity)
    : world_(world),
      rig_(std::move(rig)),
      options_(std::move(options)),
      request_(request),
      progress_(std::move(progress)),
      fidelity_(fidelity) {}

std::string SimulatorSource::Name() const {
  return "simulator (" + world_.name() + ", " + ScenarioName(request_.scenario) + ")";
}

void SimulatorSource::Produce(Emitter& out) {
  // The recorder pushes each observation in stream order on one thread.
  class Forward final : public ObservationSink {
   public:
    Forward(Emitter& out, bool as_recorded) : out_(out), as_recorded_(as_recorded) {}
    void Add(const mrpt::obs::CObservation& observation) override {
      if (!as_recorded_) return out_.Observation(next_++, observation);
      // What a rawlog would hold: written and read back by MRPT (the
      // recorder has set the JPEG quality for colour images).
      buffer_.clear();
      auto archive = mrpt::serialization::archiveFrom(buffer_);
      archive << observation;
      buffer_.Seek(0);
      const auto copy = std::dynamic_pointer_cast<mrpt::obs::CObservation>(archive.ReadObject());
      out_.Observation(next_++, *copy);
    }

   private:
    Emitter& out_;
    bool as_recorded_;
    mrpt::io::CMemoryStream buffer_;
    uint64_t next_ = 0;
  };
  Forward forward(out, fidelity_ == Fidelity::kAsRecorded);
  summary_ = Record(world_, rig_, options_, request_, forward, progress_);
}

}  // namespace evermap::sim
