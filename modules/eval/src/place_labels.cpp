#include "evermap/eval/place_labels.h"

#include <mrpt/obs/CObservationComment.h>

namespace evermap::eval {

void PlaceLabels::Observe(const io::GroundTruthItem& item) {
  const auto* c = dynamic_cast<const mrpt::obs::CObservationComment*>(item.observation);
  // In a file the comment arrives unlabelled (MRPT does not serialise its
  // label); in-process it keeps GROUND_TRUTH_PLACE.
  if (c != nullptr && (c->sensorLabel == "GROUND_TRUTH_PLACE" || c->sensorLabel.empty())) current_ = c->text;
}

}  // namespace evermap::eval
