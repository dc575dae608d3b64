// The simulator as an observation source (io/observation_source.h): a
// recording scenario streamed in-process, observation by observation, to
// the pipelines, with no rawlog in between.
//
// Fidelity: a rawlog does not hold the rendered images exactly - MRPT stores
// colour images as JPEG (rig panorama.jpeg_quality). With kAsRecorded (the
// default) every observation passes through MRPT's serialisation in memory,
// so the stream is byte for byte what reading back `evermap sim record`'s
// rawlog of the same world, options and request gives, and a pipeline
// gives the same result on either. kRendered streams the rendered
// observations untouched (lossless images, no encoding cost).
#pragma once

#include <string>

#include "evermap/io/observation_source.h"
#include "evermap/sim/recorder.h"

namespace evermap::sim {

class SimulatorSource final : public io::ObservationSource {
 public:
  enum class Fidelity { kAsRecorded, kRendered };

  // `world` must outlive the source. `progress` (may be empty) gets the done
  // fraction in [0, 1].
  SimulatorSource(const World& world, RigOptions rig, RecordOptions options, RecordRequest request,
                  std::function<void(double)> progress = {}, Fidelity fidelity = Fidelity::kAsRecorded);

  std::string Name() const override;
  // What the last Run() recorded (collisions, distance, counts).
  const RecordSummary& summary() const { return summary_; }

 protected:
  void Produce(Emitter& out) override;

 private:
  const World& world_;
  RigOptions rig_;
  RecordOptions options_;
  RecordRequest request_;
  std::function<void(double)> progress_;
  Fidelity fidelity_;
  RecordSummary summary_;
};

}  // namespace evermap::sim
