#include "evermap/eval/feature_localisation.h"

#include "evermap/core/error.h"
#include "evermap/eval/place_labels.h"
#include "evermap/io/observation_source.h"
#include "evermap/temporal/frame.h"

namespace evermap::eval {

FeatureTrialScorer::FeatureTrialScorer(const temporal::FeaturePlaceMap& map, FeatureLocalisationRequest request)
    : map_(map), request_(std::move(request)), extractor_(map.config().image_features) {
  if (!map_.fitted()) throw UsageError("feature localisation: the map is not fitted");
  for (const int order : request_.orders) {
    if (order < 0 || order > map_.config().model.max_order) {
      throw UsageError("feature localisation: order " + std::to_string(order) + " outside 0.." +
                       std::to_string(map_.config().model.max_order));
    }
    report_.per_order.push_back(OrderErrors{order, 0, 0});
  }
}

FeatureTrialScorer::~FeatureTrialScorer() = default;

void FeatureTrialScorer::Score(const mrpt::obs::CObservation& observation, const std::optional<Pose2D>& odometry,
                               const std::string& truth, const TrialVisitor& on_trial) {
  const auto frame = temporal::ImageFrameOf(observation, odometry, request_.frames);
  if (!frame) return;
  ++report_.frames;
  const vision::FeatureSet features = extractor_.Extract(*frame);
  const double t_s = temporal::ToUnixSeconds(frame->stamp());
  for (size_t k = 0; k < request_.orders.size(); ++k) {
    const temporal::FeatureLocalisation r = map_.Localise(features, t_s, request_.orders[k]);
    LocalisationTrial trial;
    trial.stamp = frame->stamp();
    trial.order = request_.orders[k];
    trial.order_index = k;
    trial.truth = truth;
    trial.chosen = r.best >= 0 ? map_.place(static_cast<size_t>(r.best)).name() : "none";
    for (const temporal::FeaturePlaceScore& s : r.scores) trial.distances.push_back(s.verified);
    if (!trial.truth.empty()) {
      ++report_.per_order[k].labelled;
      if (!trial.correct()) ++report_.per_order[k].errors;
    }
    if (on_trial) on_trial(trial);
  }
}

TemporalLocalisationReport EvaluateFeatureLocalisation(io::ObservationSource& source,
                                                       const temporal::FeaturePlaceMap& map,
                                                       const FeatureLocalisationRequest& request,
                                                       const std::function<void(const LocalisationTrial&)>& on_trial) {
  FeatureTrialScorer scorer(map, request);
  PlaceLabels labels;
  source.Run([&](const io::SourceItem& item) { scorer.Score(*item.observation, item.odometry, labels.current(), on_trial); },
             labels.Visitor());
  return scorer.report();
}

std::vector<std::string> PlaceNames(const temporal::FeaturePlaceMap& map) {
  std::vector<std::string> names;
  for (const temporal::FeaturePlace& p : map.places()) names.push_back(p.name());
  return names;
}

}  // namespace evermap::eval
