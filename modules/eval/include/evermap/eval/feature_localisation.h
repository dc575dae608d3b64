// Error rates of place recognition by spectral image features
// (temporal/feature_place_map.h) against the ground-truth place labels of a
// run (place_labels.h): the Table I protocol of Krajník et al. for the image
// modality, as temporal_localisation.h is for occupancy. Every image frame
// of the source (temporal/place_feature_frames.h) has its features extracted
// once and is then localised with each requested order; a frame counts for
// an order's error rate when it carries a label, and is an error when the
// winning place is not the labelled one (or no place has a single tentative
// correspondence: chosen "none"; when no place verifies any, the tentative
// ones decide, feature_place_map.h step 5). Odometry is not used: the
// answer depends on the image and its time only.
//
// The trials are LocalisationTrial rows of temporal localisation, so both
// modalities share one CSV (`places localise --csv` = `temporal localise
// --csv`): there `distances` hold each place's similarity, the number of
// epipolar-verified correspondences (higher is better).
#pragma once

#include <functional>
#include <vector>

#include "evermap/eval/temporal_localisation.h"
#include "evermap/temporal/feature_place_map.h"
#include "evermap/temporal/place_feature_frames.h"

namespace evermap::eval {

struct FeatureLocalisationRequest {
  std::vector<int> orders;             // each in 0..map max_order
  temporal::ImageFrameOptions frames;  // which observations are image frames (sensor, image_label)
};

// The per-observation step of EvaluateFeatureLocalisation, for callers that
// stream one source into several evaluations (the Table I experiment).
// UsageError for an order the map does not keep or an unfitted map.
class FeatureTrialScorer {
 public:
  // `map` must outlive the scorer.
  FeatureTrialScorer(const temporal::FeaturePlaceMap& map, FeatureLocalisationRequest request);
  ~FeatureTrialScorer();
  // Scores `observation` with every order if it is an image frame
  // (`truth`: the label in force, "" for none).
  void Score(const mrpt::obs::CObservation& observation, const std::optional<Pose2D>& odometry,
             const std::string& truth, const TrialVisitor& on_trial = {});
  const TemporalLocalisationReport& report() const { return report_; }

 private:
  const temporal::FeaturePlaceMap& map_;
  FeatureLocalisationRequest request_;
  temporal::FrameFeatures extractor_;
  TemporalLocalisationReport report_;
};

// Runs the source once. `on_trial` (may be empty) sees every trial in order.
TemporalLocalisationReport EvaluateFeatureLocalisation(
    io::ObservationSource& source, const temporal::FeaturePlaceMap& map, const FeatureLocalisationRequest& request,
    const std::function<void(const LocalisationTrial&)>& on_trial = {});

// The place names of a map, in index order (for LocalisationCsvHeader).
std::vector<std::string> PlaceNames(const temporal::FeaturePlaceMap& map);

}  // namespace evermap::eval
