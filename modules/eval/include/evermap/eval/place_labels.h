// Ground-truth place names of a run, read from an observation source's side
// channel (io/observation_source.h, rule 2): the simulator's patrol emits a
// GROUND_TRUTH_PLACE CObservationComment whose text is the place name before
// the observations taken there, so the label in force labels the
// observations that follow it. Evaluation only; no algorithm reads this.
#pragma once

#include <string>

#include "evermap/io/observation_source.h"

namespace evermap::eval {

class PlaceLabels {
 public:
  // Pass as the ground-truth visitor of ObservationSource::Run.
  io::GroundTruthVisitor Visitor() {
    return [this](const io::GroundTruthItem& item) { Observe(item); };
  }
  void Observe(const io::GroundTruthItem& item);
  // The place name in force; empty before the first label.
  const std::string& current() const { return current_; }

 private:
  std::string current_;
};

}  // namespace evermap::eval
