// Place recognition by occupancy (Krajník et al. §IV-A): the current cloud
// is aligned to every place's map, ray cast into that place's octree, and
// the observed cells are compared with the place's predicted occupancy p(t)
// at the observation time (place_score.h). Order 0 compares with the static
// (mean) map, orders 1..max with the spectral prediction.
//
// Score (LocalisationOptions::score):
//   log_likelihood (default): the log-likelihood ratio of the observed cells
//     under p(t) against an uninformed map; the largest wins. It uses how
//     sure each prediction is, and a place only gains from cells it knows.
//   hamming (the paper's): the Hamming distance to s'(t) = p(t) >= threshold
//     over the cells both observe, divided by their number; the smallest
//     wins.
// Why the default changed: in the simulated office (Table I, 8 places, a
// training week) every Hamming error is at two pairs of places the sensor
// cannot tell apart at some hours: the point-symmetric desk rows, and the
// entrance with its door closed (19:30-07:00) against the shelves, both a
// flat surface ~1 m ahead (Hamming 0.058 against 0.059 on average). There
// the decision hangs on a few cells, and 81-87 % of the entrance's
// mismatches are cells predicted at 0.3 <= p <= 0.7 that Hamming counts as
// full mismatches, so the spectral orders, whose predictions move such
// cells across 0.5, erred more than the static map (12.1-13.0 % against
// 11.5 %, next day). The likelihood ratio gives uncertain cells little
// weight and credits the entrance for the cells only its map explains
// (89 against 77 per frame): orders 1-4 then err 9.0-9.1 % against 11.2 %
// (next day) and 7.6-8.0 % against 9.5 % (91 days later). The floor hardly
// matters (0.01-0.2 move these by less than 1 point).
// Either way, a place scores only with min_common_cells cells in common.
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
  double log_likelihood = 0.0;  // log-likelihood ratio in nats (0 if too few common cells)
  uint32_t common = 0;
  uint32_t mismatches = 0;
  bool scored = false;  // at least min_common_cells in common
  // The value the options' rule compares: distance (hamming, lower wins) or
  // log_likelihood (higher wins).
  double Value(PlaceScoreRule rule) const { return rule == PlaceScoreRule::kHamming ? distance : log_likelihood; }
};

struct LocalisationResult {
  int best = -1;  // place index, -1 if no place has enough common cells; ties: the lower index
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
  const LocalisationOptions& options() const { return options_; }

 private:
  const TemporalMap& map_;
  RegistrationOptions registration_;
  LocalisationOptions options_;
  std::vector<std::unique_ptr<PointIndex>> references_;
};

}  // namespace evermap::temporal
