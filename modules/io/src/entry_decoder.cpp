#include "entry_decoder.h"

#include <mrpt/maps/registerAllClasses.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/obs/CObservationBeaconRanges.h>
#include <mrpt/obs/CObservationBearingRange.h>
#include <mrpt/obs/CObservationImage.h>
#include <mrpt/obs/CObservationRange.h>
#include <mrpt/obs/CObservationStereoImages.h>
#include <mrpt/obs/CObservationVelodyneScan.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/obs/registerAllClasses.h>
#include <mrpt/serialization/CArchive.h>

#include <new>
#include <string_view>
#include <vector>

#include "evermap/core/error.h"
#include "evermap/core/text.h"

namespace evermap::io {
namespace {

// A CArchive over a ByteSource that refuses partial reads: MRPT's CArchive
// only throws when *zero* bytes arrive, so a short read at the end of a file
// would otherwise be taken as data. Records that the end of data was hit.
class StrictArchive : public mrpt::serialization::CArchive {
 public:
  explicit StrictArchive(ByteSource& source) : source_(source) {}
  bool hit_end() const { return hit_end_; }
  std::string getArchiveDescription() const override { return "evermap rawlog reader"; }

 protected:
  size_t write(const void*, size_t) override { return 0; }
  size_t read(void* buffer, size_t count) override {
    const size_t n = source_.Read(buffer, count);
    if (n < count) {
      hit_end_ = true;
      return 0;
    }
    return n;
  }

 private:
  ByteSource& source_;
  bool hit_end_ = false;
};

// "mrpt::obs::CSensoryFrame" -> "CSensoryFrame".
std::string ShortName(const mrpt::serialization::CSerializable& object) {
  const std::string name = object.GetRuntimeClass()->className;
  const auto colon = name.rfind("::");
  return Printable(colon == std::string::npos ? name : name.substr(colon + 2));
}

Ticks StampOf(const mrpt::Clock::time_point& t) { return t.time_since_epoch().count(); }

void SetImage(const mrpt::img::CImage& image, ItemInfo& item) {
  if (image.isExternallyStored()) {
    item.image_external = true;  // never load it: that reads other files
    return;
  }
  item.image_width = static_cast<uint32_t>(image.getWidth());
  item.image_height = static_cast<uint32_t>(image.getHeight());
}

ItemInfo Describe(const mrpt::obs::CObservation& obs) {
  using namespace mrpt::obs;
  ItemInfo item;
  item.class_name = ShortName(obs);
  item.sensor_label = Printable(obs.sensorLabel);  // may be damaged bytes
  item.stamp = StampOf(obs.timestamp);
  if (const auto* scan = dynamic_cast<const CObservation2DRangeScan*>(&obs)) {
    item.scan_size = static_cast<uint32_t>(scan->getScanSize());
  } else if (const auto* rgbd = dynamic_cast<const CObservation3DRangeScan*>(&obs)) {
    if (rgbd->hasRangeImage && !rgbd->rangeImage_isExternallyStored()) {
      item.image_width = static_cast<uint32_t>(rgbd->rangeImage.cols());
      item.image_height = static_cast<uint32_t>(rgbd->rangeImage.rows());
    } else if (rgbd->hasIntensityImage) {
      SetImage(rgbd->intensityImage, item);
    }
    if (rgbd->hasPoints3D && !rgbd->points3D_isExternallyStored()) {
      item.scan_size = static_cast<uint32_t>(rgbd->points3D_x.size());
    }
    item.image_external = rgbd->rangeImage_isExternallyStored();
  } else if (const auto* img = dynamic_cast<const CObservationImage*>(&obs)) {
    SetImage(img->image, item);
  } else if (const auto* stereo = dynamic_cast<const CObservationStereoImages*>(&obs)) {
    SetImage(stereo->imageLeft, item);
  } else if (const auto* range = dynamic_cast<const CObservationRange*>(&obs)) {
    item.scan_size = static_cast<uint32_t>(range->sensedData.size());
  } else if (const auto* beacons = dynamic_cast<const CObservationBeaconRanges*>(&obs)) {
    item.scan_size = static_cast<uint32_t>(beacons->sensedData.size());
  } else if (const auto* br = dynamic_cast<const CObservationBearingRange*>(&obs)) {
    item.scan_size = static_cast<uint32_t>(br->sensedData.size());
  } else if (const auto* velo = dynamic_cast<const CObservationVelodyneScan*>(&obs)) {
    item.scan_size = static_cast<uint32_t>(velo->scan_packets.size());
  }
  return item;
}

// Fills `entry` from a decoded object; false if it is not a rawlog entry.
bool Summarise(const mrpt::serialization::CSerializable& object, EntryInfo& entry) {
  using namespace mrpt::obs;
  entry.class_name = ShortName(object);
  if (const auto* sf = dynamic_cast<const CSensoryFrame*>(&object)) {
    entry.kind = EntryKind::kSensoryFrame;
    for (const auto& obs : *sf) {
      if (obs) entry.items.push_back(Describe(*obs));
    }
    return true;
  }
  if (const auto* actions = dynamic_cast<const CActionCollection*>(&object)) {
    entry.kind = EntryKind::kActionCollection;
    for (const auto& action : *actions) {
      if (!action) continue;
      ItemInfo item;
      item.class_name = ShortName(*action);
      item.stamp = StampOf(action->timestamp);
      entry.items.push_back(item);
    }
    return true;
  }
  if (const auto* obs = dynamic_cast<const CObservation*>(&object)) {
    entry.items.push_back(Describe(*obs));
    return true;
  }
  return false;
}

// MRPT nests exception texts ("==== MRPT exception ====", "Message: ...",
// location, backtrace) once per object being parsed. Keep the chain of
// objects and the innermost message: "in CSensoryFrame > CObservation2D...:
// <what went wrong>".
std::string Reason(const std::exception& e) {
  const std::string text = e.what();
  static constexpr std::string_view kMessage = "Message:";
  static constexpr std::string_view kParsing = "while parsing typed object '";
  std::vector<std::string> objects;
  std::string innermost;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + pos, end - pos);
    pos = end + 1;
    if (line.substr(0, kMessage.size()) != kMessage) continue;
    line.remove_prefix(kMessage.size());
    while (!line.empty() && line.front() == ' ') line.remove_prefix(1);
    const size_t at = line.find(kParsing);
    if (at != std::string_view::npos) {
      const size_t name_begin = at + kParsing.size();
      const size_t name_end = line.find('\'', name_begin);
      if (name_end != std::string_view::npos) {
        std::string name(line.substr(name_begin, name_end - name_begin));
        if (name.find(' ') == std::string::npos) objects.push_back(name);
      }
      continue;
    }
    innermost = line;
  }
  if (innermost.empty()) {  // not an MRPT-formatted exception
    innermost = text.substr(0, text.find('\n'));
  }
  if (const size_t hint = innermost.find(" (Perhaps"); hint != std::string::npos) {
    innermost.resize(hint);
  }
  if (innermost.size() > 300) innermost = innermost.substr(0, 300) + "...";
  innermost = Printable(innermost);
  std::string chain;
  for (const std::string& o : objects) chain += (chain.empty() ? "" : " > ") + o;
  return chain.empty() ? innermost : "in " + chain + ": " + innermost;
}

constexpr const char* kTooLarge =
    "a size field in the entry is implausibly large (decoding exceeded its memory budget)";

std::string Where(const std::string& path, uint64_t index, uint64_t offset, bool compressed) {
  return path + ": entry " + std::to_string(index) + " at byte offset " + std::to_string(offset) +
         (compressed ? " (of the uncompressed stream)" : "");
}

}  // namespace

void RegisterRawlogClasses() {
  mrpt::obs::registerAllClasses_mrpt_obs();
  mrpt::maps::registerAllClasses_mrpt_maps();
}

ScanOutcome DecodeEntries(ByteSource& source, const std::string& path,
                          const std::function<void(const EntryInfo&)>& on_entry) {
  ScanOutcome outcome;
  outcome.compressed = source.compressed();
  outcome.file_bytes = source.file_size();
  StrictArchive archive(source);
  auto fail = [&](ScanStatus status, uint64_t offset, const std::string& why) {
    outcome.status = status;
    outcome.error_entry = outcome.entries;
    outcome.error_offset = offset;
    outcome.stream_bytes = source.position();
    outcome.message = Where(path, outcome.entries, offset, outcome.compressed) + ": " + why;
    return outcome;
  };

  while (true) {
    const uint64_t begin = source.position();
    try {
      if (source.AtEnd()) break;
    } catch (const DataError&) {
      return fail(ScanStatus::kCorrupt, begin, source.corruption());
    }
    EntryInfo entry;
    entry.index = outcome.entries;
    entry.begin_offset = begin;
    try {
      const auto object = archive.ReadObject();
      if (!object) return fail(ScanStatus::kCorrupt, begin, "the entry is a null object");
      if (!Summarise(*object, entry)) {
        return fail(ScanStatus::kCorrupt, begin,
                    "the entry is a " + ShortName(*object) +
                        ", not an observation, sensory frame or action collection");
      }
    } catch (const std::bad_alloc&) {
      return fail(ScanStatus::kCorrupt, begin, kTooLarge);
    } catch (const std::exception& e) {
      // MRPT may rethrow the underlying error under its own type.
      if (!source.corruption().empty()) return fail(ScanStatus::kCorrupt, begin, source.corruption());
      const std::string what = e.what();
      if (what.find("bad_alloc") != std::string::npos || what.find("bad_array_new_length") != std::string::npos) {
        return fail(ScanStatus::kCorrupt, begin, kTooLarge);
      }
      if (archive.hit_end()) {
        const bool gz = source.gzip_truncated();
        return fail(ScanStatus::kTruncated, begin,
                    std::string("the file is truncated: ") +
                        (gz ? "the gzip stream ends" : "the data ends") + " at byte " +
                        std::to_string(source.position()) + " inside this entry");
      }
      return fail(ScanStatus::kCorrupt, begin, "MRPT could not decode it: " + Reason(e));
    }
    entry.end_offset = source.position();
    on_entry(entry);
    ++outcome.entries;
  }

  outcome.stream_bytes = source.position();
  if (source.gzip_truncated()) {
    return fail(ScanStatus::kTruncated, source.position(),
                "the file is truncated: the gzip stream ends without its trailer");
  }
  if (outcome.entries == 0) {
    fail(ScanStatus::kTruncated, 0, "");
    outcome.message = path + (source.file_size() == 0 ? ": the file is empty (0 bytes), not a rawlog"
                                                       : ": the file holds no rawlog entries");
    return outcome;
  }
  outcome.message = path + ": " + std::to_string(outcome.entries) + " entries, clean end of file";
  return outcome;
}

}  // namespace evermap::io
