// Reading a rawlog's observations in this process, for the pipelines
// (teach, daily update, localisation, temporal maps).
//
// MRPT's loader must never see a corrupt file (rawlog_scan.h), so
// ReadObservations() first proves with ScanRawlog() that every entry
// decodes, and only then deserialises the entries with MRPT in order. A
// truncated or corrupt file is a DataError carrying the scan's message (file,
// entry index, byte offset) before any observation is delivered.
//
// Delivered: plain observations, and every observation of a sensory frame,
// in file order. Action collections (CActionRobotMovement2D etc.) are
// skipped: evermap's pipelines take odometry from CObservationOdometry.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "evermap/io/rawlog_scan.h"

namespace mrpt::obs {
class CObservation;
}

namespace evermap::io {

// entry: index of the top-level rawlog entry the observation came from.
using ObservationVisitor =
    std::function<void(uint64_t entry, const std::shared_ptr<mrpt::obs::CObservation>& observation)>;

// Returns the number of observations delivered. IoError if the file cannot
// be opened, DataError if it is not a clean rawlog. Exceptions thrown by
// `visit` propagate unchanged.
uint64_t ReadObservations(const std::string& path, const RawlogScanOptions& options,
                          const ObservationVisitor& visit);

}  // namespace evermap::io
