#include "evermap/io/rawlog_reader.h"

#include <algorithm>

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>

#include "entry_decoder.h"
#include "evermap/core/error.h"

namespace evermap::io {

uint64_t ReadObservations(const std::string& path, const RawlogScanOptions& options,
                          const ObservationVisitor& visit, const ActionVisitor& on_action,
                          uint64_t max_entries) {
  const ScanOutcome scan = ScanRawlog(path, options, [](const EntryInfo&) {});
  if (scan.status != ScanStatus::kClean) throw DataError(scan.message);

  RegisterRawlogClasses();
  mrpt::io::CFileGZInputStream file;
  if (!file.open(path)) throw IoError(path + ": cannot open for reading");
  auto archive = mrpt::serialization::archiveFrom(file);
  uint64_t delivered = 0;
  const uint64_t entries = max_entries != 0 ? std::min(max_entries, scan.entries) : scan.entries;
  for (uint64_t entry = 0; entry < entries; ++entry) {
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
    } else if (auto actions = std::dynamic_pointer_cast<mrpt::obs::CActionCollection>(object)) {
      if (!on_action) continue;
      const mrpt::obs::CActionCollection& collection = *actions;
      for (size_t i = 0; i < collection.size(); ++i) on_action(entry, collection.get(i));
    }
  }
  return delivered;
}

}  // namespace evermap::io
