// Reading a rawlog's entries in this process: the low-level reader under
// RawlogSource (rawlog_source.h), which is what the pipelines use - it adds
// the odometry policy and the ground-truth side channel.
//
// MRPT's loader must never see a corrupt file (rawlog_scan.h), so
// ReadObservations() first proves with ScanRawlog() that every entry
// decodes, and only then deserialises the entries with MRPT in order. A
// truncated or corrupt file is a DataError carrying the scan's message (file,
// entry index, byte offset) before any observation is delivered.
//
// Delivered, in file order: plain observations and every observation of a
// sensory frame to `visit`; every action of an action collection (e.g. the
// CActionRobotMovement2D odometry of action/sensory-frame rawlogs) to
// `on_action`, when one is given.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "evermap/io/rawlog_scan.h"

namespace mrpt::obs {
class CAction;
class CObservation;
}  // namespace mrpt::obs

namespace evermap::io {

// entry: index of the top-level rawlog entry the observation came from.
using ObservationVisitor =
    std::function<void(uint64_t entry, const std::shared_ptr<mrpt::obs::CObservation>& observation)>;

using ActionVisitor = std::function<void(uint64_t entry, const mrpt::obs::CAction& action)>;

// Returns the number of observations delivered. Reads the first
// `max_entries` top-level entries only, if not 0. IoError if the file cannot
// be opened, DataError if it is not a clean rawlog. Exceptions thrown by
// the visitors propagate unchanged.
uint64_t ReadObservations(const std::string& path, const RawlogScanOptions& options,
                          const ObservationVisitor& visit, const ActionVisitor& on_action = {},
                          uint64_t max_entries = 0);

}  // namespace evermap::io
