// Place recognition by occupancy (Krajník et al. §IV-A): the current cloud
// is aligned to every place's map, ray cast into that place's octree, and
// compared cell by cell with the place's predicted occupancy s'(t) at the
// observation time. The Hamming distance over the cells both observe,
// divided by their number, scores the place; the smallest score wins.
// Order 0 compares with the static (mean) map, orders 1..max with the
// spectral prediction.
//
// Alignment: planar ICP to the place's reference cloud starting from the
// place pose itself (the robot is assumed to stand at one of the places),
// so the answer does not depend on odometry.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "evermap/temporal/frame.h"
#include "evermap/temporal/registration.h"
#include "evermap/temporal/temporal_map.h"
#include "evermap/temporal/temporal_options.h"

namespace evermap::temporal {

// One frame aligned to one place: the cells of that place it observes.
struct PlaceObservation {
  IcpResult icp;
  std::vector<uint32_t> cells;   // cells of the place map the frame observes
  std::vector<uint8_t> occupied; // the observed state of each
};

struct PlaceScore {
  double distance = 1.0;  // normalised Hamming distance (1 if too few common cells)
  uint32_t common = 0;
  uint32_t mismatches = 0;
};

struct LocalisationResult {
  int best = -1;  // place index, -1 if no place has enough common cells
  std::vector<PlaceScore> scores;  // by place
};

class Localiser {
 public:
  // `map` must outlive the localiser. ConfigError for invalid options.
  Localiser(const TemporalMap& map, RegistrationOptions registration, LocalisationOptions options);
  ~Localiser();

  // Aligns the frame to every place (independent of the order).
  std::vector<PlaceObservation> Observe(const RangeFrame& frame) const;
  // Scores the aligned frame against the places predicted at t with `order`.
  LocalisationResult Score(const std::vector<PlaceObservation>& observed, double t_s, int order) const;

 private:
  const TemporalMap& map_;
  RegistrationOptions registration_;
  LocalisationOptions options_;
  std::vector<std::unique_ptr<PointIndex>> references_;
};

}  // namespace evermap::temporal
