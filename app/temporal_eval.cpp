#include "temporal_eval.h"

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/obs/CObservationComment.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>

#include "evermap/core/error.h"
#include "evermap/io/rawlog_scan.h"

namespace evermap::app {

std::map<Ticks, std::string> ReadPlaceLabels(const std::string& path) {
  const io::ScanOutcome scan = io::ScanRawlog(path, io::RawlogScanOptions{}, [](const io::EntryInfo&) {});
  if (scan.status != io::ScanStatus::kClean) throw DataError(scan.message);
  std::map<Ticks, std::string> labels;
  std::string current;  // the label applies to the range frames that follow it
  mrpt::io::CFileGZInputStream in;
  if (!in.open(path)) throw IoError(path + ": cannot open");
  auto archive = mrpt::serialization::archiveFrom(in);
  for (uint64_t i = 0; i < scan.entries; ++i) {
    mrpt::serialization::CSerializable::Ptr obj;
    try {
      archive >> obj;
    } catch (const std::exception& e) {
      throw DataError(path + ": entry " + std::to_string(i) + ": " + e.what());
    }
    const auto* obs = dynamic_cast<const mrpt::obs::CObservation*>(obj.get());
    if (obs == nullptr) continue;
    const auto* c = dynamic_cast<const mrpt::obs::CObservationComment*>(obs);
    // MRPT does not serialise a comment's sensor label, so in a file the
    // simulator's GROUND_TRUTH_PLACE comments arrive unlabelled.
    if (c != nullptr && (c->sensorLabel == "GROUND_TRUTH_PLACE" || c->sensorLabel.empty())) {
      current = c->text;
    } else if (!current.empty() && (dynamic_cast<const mrpt::obs::CObservation3DRangeScan*>(obs) ||
                                    dynamic_cast<const mrpt::obs::CObservation2DRangeScan*>(obs))) {
      labels[obs->timestamp.time_since_epoch().count()] = current;
    }
  }
  return labels;
}

}  // namespace evermap::app
