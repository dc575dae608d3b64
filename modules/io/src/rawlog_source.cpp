#include "evermap/io/rawlog_source.h"

#include <mrpt/obs/CAction.h>
#include <mrpt/obs/CObservation.h>

#include "evermap/io/rawlog_reader.h"

namespace evermap::io {

void RawlogSource::Produce(Emitter& out) {
  ReadObservations(
      path_, options_,
      [&](uint64_t entry, const std::shared_ptr<mrpt::obs::CObservation>& obs) {
        out.Observation(entry, *obs);
      },
      [&](uint64_t entry, const mrpt::obs::CAction& action) { out.Action(entry, action); },
      max_entries_);
}

}  // namespace evermap::io
