// Evaluation-only access to a rawlog's ground-truth place labels (the
// simulator's CObservationComment "GROUND_TRUTH_PLACE"). Only the app's
// evaluation reads these; the temporal module never does.
#pragma once

#include <map>
#include <string>

#include "evermap/core/time.h"

namespace evermap::app {

// Range-frame stamp → labelled place name: each GROUND_TRUTH_PLACE comment
// labels the range observations that follow it. DataError for an
// undecodable rawlog.
std::map<Ticks, std::string> ReadPlaceLabels(const std::string& rawlog_path);

}  // namespace evermap::app
