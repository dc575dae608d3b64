#include "evermap/eval/temporal_localisation.h"

#include <cstdio>

#include "evermap/eval/place_labels.h"
#include "evermap/io/observation_source.h"

namespace evermap::eval {

TemporalTrialScorer::TemporalTrialScorer(const temporal::TemporalMap& map, const temporal::Localiser& localiser,
                                         TemporalLocalisationRequest request)
    : map_(map), localiser_(localiser), request_(std::move(request)) {
  for (const int order : request_.orders) report_.per_order.push_back(OrderErrors{order, 0, 0});
}

void TemporalTrialScorer::Score(const mrpt::obs::CObservation& observation, const std::optional<Pose2D>& odometry,
                                const std::string& truth, const TrialVisitor& on_trial) {
  const auto frame = temporal::RangeFrameOf(observation, odometry, request_.frames);
  if (!frame || frame->points_sensor.empty()) return;
  if (!request_.sensor.empty() && frame->sensor_label != request_.sensor) return;
  ++report_.frames;
  const auto observed = localiser_.Observe(*frame);
  for (size_t k = 0; k < request_.orders.size(); ++k) {
    const temporal::LocalisationResult r =
        localiser_.Score(observed, temporal::ToUnixSeconds(frame->stamp), request_.orders[k]);
    LocalisationTrial trial;
    trial.stamp = frame->stamp;
    trial.order = request_.orders[k];
    trial.order_index = k;
    trial.truth = truth;
    trial.chosen = r.best >= 0 ? map_.places[static_cast<size_t>(r.best)].name() : "none";
    const temporal::PlaceScoreRule rule = localiser_.options().score;
    for (const temporal::PlaceScore& s : r.scores) trial.distances.push_back(s.Value(rule));
    if (!trial.truth.empty()) {
      ++report_.per_order[k].labelled;
      if (!trial.correct()) ++report_.per_order[k].errors;
    }
    if (on_trial) on_trial(trial);
  }
}

TemporalLocalisationReport EvaluateTemporalLocalisation(io::ObservationSource& source,
                                                        const temporal::TemporalMap& map,
                                                        const temporal::Localiser& localiser,
                                                        const TemporalLocalisationRequest& request,
                                                        const std::function<void(const LocalisationTrial&)>& on_trial) {
  TemporalTrialScorer scorer(map, localiser, request);
  PlaceLabels labels;
  source.Run([&](const io::SourceItem& item) { scorer.Score(*item.observation, item.odometry, labels.current(), on_trial); },
             labels.Visitor());
  return scorer.report();
}

std::string LocalisationCsvHeader(const temporal::TemporalMap& map) {
  std::vector<std::string> names;
  for (const temporal::PlaceMap& p : map.places) names.push_back(p.name());
  return LocalisationCsvHeader(names);
}

std::string LocalisationCsvHeader(std::span<const std::string> place_names) {
  std::string csv = "stamp,order,truth,chosen,correct";
  for (const std::string& name : place_names) csv += ",d_" + name;
  return csv + "\n";
}

std::string LocalisationCsvRow(const LocalisationTrial& t) {
  std::string row = FormatIsoUtc(t.stamp) + "," + std::to_string(t.order) + "," + t.truth + "," + t.chosen + "," +
                    (t.truth.empty() ? "" : t.correct() ? "1" : "0");
  char buf[32];
  for (const double d : t.distances) {
    std::snprintf(buf, sizeof(buf), ",%.4f", d);
    row += buf;
  }
  return row + "\n";
}

}  // namespace evermap::eval
