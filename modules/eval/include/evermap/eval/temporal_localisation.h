// Error rates of place recognition by occupancy (temporal/localisation.h)
// against the ground-truth place labels of a run (place_labels.h): the
// Table I protocol of Krajník et al. for the occupancy modality. Every range
// frame of the source is aligned to every place once and then scored with
// each requested spectral order; a frame counts for an order's error rate
// when it carries a label, and is an error when the best place is not the
// labelled one (or no place could be scored).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "evermap/core/time.h"
#include "evermap/temporal/localisation.h"
#include "evermap/temporal/range_frames.h"

namespace evermap::io {
class ObservationSource;
}

namespace mrpt::obs {
class CObservation;
}

namespace evermap::eval {

// One frame scored with one order.
struct LocalisationTrial {
  Ticks stamp = 0;
  int order = 0;
  size_t order_index = 0;  // index into the requested orders
  std::string truth;       // empty: the frame has no label
  std::string chosen;      // place name, or "none"
  bool correct() const { return chosen == truth; }
  // By place, the score the localiser's rule compares (Localiser::options().score):
  // log-likelihood ratio in nats (higher wins) or normalised Hamming distance
  // (lower wins); image features: verified correspondences (higher wins).
  std::vector<double> distances;
};

struct OrderErrors {
  int order = 0;
  uint64_t labelled = 0;
  uint64_t errors = 0;
  double rate() const { return labelled > 0 ? static_cast<double>(errors) / static_cast<double>(labelled) : 0.0; }
};

struct TemporalLocalisationReport {
  uint64_t frames = 0;  // frames scored (non-empty, of the selected sensor)
  std::vector<OrderErrors> per_order;
};

struct TemporalLocalisationRequest {
  std::vector<int> orders;  // each in 0..map max_order
  std::string sensor;       // only frames of this sensor label; empty = all
  temporal::RangeFrameOptions frames;  // how observations become range frames
};

using TrialVisitor = std::function<void(const LocalisationTrial&)>;

// The per-observation step of EvaluateTemporalLocalisation, for callers that
// stream one source into several evaluations (the Table I experiment).
class TemporalTrialScorer {
 public:
  // `map` and `localiser` must outlive the scorer.
  TemporalTrialScorer(const temporal::TemporalMap& map, const temporal::Localiser& localiser,
                      TemporalLocalisationRequest request);
  // Scores `observation` with every order if it is a non-empty range frame
  // of the selected sensor (`truth`: the label in force, "" for none).
  void Score(const mrpt::obs::CObservation& observation, const std::optional<Pose2D>& odometry,
             const std::string& truth, const TrialVisitor& on_trial = {});
  const TemporalLocalisationReport& report() const { return report_; }

 private:
  const temporal::TemporalMap& map_;
  const temporal::Localiser& localiser_;
  TemporalLocalisationRequest request_;
  TemporalLocalisationReport report_;
};

// Runs the source once. `on_trial` (may be empty) sees every trial in order.
TemporalLocalisationReport EvaluateTemporalLocalisation(
    io::ObservationSource& source, const temporal::TemporalMap& map, const temporal::Localiser& localiser,
    const TemporalLocalisationRequest& request, const std::function<void(const LocalisationTrial&)>& on_trial = {});

// The per-trial CSV of `temporal localise --csv`:
// stamp,order,truth,chosen,correct,d_<place>... (stamp ISO UTC, correct 1/0,
// empty without a label; the per-place scores with 4 decimals).
std::string LocalisationCsvHeader(const temporal::TemporalMap& map);
// The same header for any modality's places (feature_localisation.h).
std::string LocalisationCsvHeader(std::span<const std::string> place_names);
std::string LocalisationCsvRow(const LocalisationTrial& trial);

}  // namespace evermap::eval
