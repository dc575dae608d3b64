#include "evermap/eval/temporal_localisation.h"

#include <cstdio>

#include "evermap/eval/place_labels.h"
#include "evermap/io/observation_source.h"

namespace evermap::eval {

TemporalLocalisationReport EvaluateTemporalLocalisation(io::ObservationSource& source,
                                                        const temporal::TemporalMap& map,
                                                        const temporal::Localiser& localiser,
                                                        const TemporalLocalisationRequest& request,
                                                        const std::function<void(const LocalisationTrial&)>& on_trial) {
  TemporalLocalisationReport report;
  for (const int order : request.orders) report.per_order.push_back(OrderErrors{order, 0, 0});
  PlaceLabels labels;
  source.Run(
      [&](const io::SourceItem& item) {
        const auto frame = temporal::RangeFrameOf(*item.observation, item.odometry, request.frames);
        if (!frame || frame->points_sensor.empty()) return;
        if (!request.sensor.empty() && frame->sensor_label != request.sensor) return;
        ++report.frames;
        const auto observed = localiser.Observe(*frame);
        for (size_t k = 0; k < request.orders.size(); ++k) {
          const temporal::LocalisationResult r = localiser.Score(observed, temporal::ToUnixSeconds(frame->stamp), request.orders[k]);
          LocalisationTrial trial;
          trial.stamp = frame->stamp;
          trial.order = request.orders[k];
          trial.order_index = k;
          trial.truth = labels.current();
          trial.chosen = r.best >= 0 ? map.places[static_cast<size_t>(r.best)].name() : "none";
          for (const temporal::PlaceScore& s : r.scores) trial.distances.push_back(s.distance);
          if (!trial.truth.empty()) {
            ++report.per_order[k].labelled;
            if (!trial.correct()) ++report.per_order[k].errors;
          }
          if (on_trial) on_trial(trial);
        }
      },
      labels.Visitor());
  return report;
}

std::string LocalisationCsvHeader(const temporal::TemporalMap& map) {
  std::string csv = "stamp,order,truth,chosen,correct";
  for (const temporal::PlaceMap& p : map.places) csv += ",d_" + p.name();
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
