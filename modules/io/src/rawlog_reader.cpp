#include "evermap/io/rawlog_reader.h"

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>

#include "entry_decoder.h"
#include "evermap/core/error.h"

namespace evermap::io {

uint64_t ReadObservations(const std::string& path, const RawlogScanOptions& options,
                          const ObservationVisitor& visit) {
  const ScanOutcome scan = ScanRawlog(path, options, [](const EntryInfo&) {});
  if (scan.status != ScanStatus::kClean) throw DataError(scan.message);

  RegisterRawlogClasses();
  mrpt::io::CFileGZInputStream file;
  if (!file.open(path)) throw IoError(path + ": cannot open for reading");
  auto archive = mrpt::serialization::archiveFrom(file);
  uint64_t delivered = 0;
  for (uint64_t entry = 0; entry < scan.entries; ++entry) {
    mrpt::serialization::CSerializable::Ptr object;
    try {
      object = archive.ReadObject();
    } catch (const std::exception& e) {
      // The scan decoded this entry, so the file changed underneath us.
      throw DataError(path + ": entry " + std::to_string(entry) +
                      " no longer decodes (was the file modified during the run?): " + e.what());
    }
    if (auto obs = std::dynamic_pointer_cast<mrpt::obs::CObservation>(object)) {
      visit(entry, obs);
      ++delivered;
    } else if (auto frame = std::dynamic_pointer_cast<mrpt::obs::CSensoryFrame>(object)) {
      for (const auto& o : *frame) {
        if (!o) continue;
        visit(entry, o);
        ++delivered;
      }
    }
  }
  return delivered;
}

}  // namespace evermap::io
