#include "recorded_patrol.h"

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/serialization/CArchive.h>

namespace evermap::eval::internal {
namespace {

// The observation as a rawlog holds it: written and read back by MRPT (the
// recorder has set the JPEG quality of colour images), as SimulatorSource's
// kAsRecorded does.
class AsRecorded {
 public:
  const mrpt::obs::CObservation& Copy(const mrpt::obs::CObservation& observation) {
    buffer_.clear();
    auto archive = mrpt::serialization::archiveFrom(buffer_);
    archive << observation;
    buffer_.Seek(0);
    copy_ = std::dynamic_pointer_cast<mrpt::obs::CObservation>(archive.ReadObject());
    return *copy_;
  }

 private:
  mrpt::io::CMemoryStream buffer_;
  mrpt::obs::CObservation::Ptr copy_;
};

}  // namespace

KeptRawlog StreamRun(const sim::World& world, const sim::RigOptions& rig, const sim::RecordOptions& record,
                            const sim::RecordRequest& request, std::function<void(double)> progress,
                            const std::string& rawlog, const io::RawlogWriterOptions& rawlog_options,
                            const io::ItemVisitor& visit, const io::GroundTruthVisitor& ground_truth) {
  if (rawlog.empty()) {
    sim::SimulatorSource source(world, rig, record, request, std::move(progress));
    source.Run(visit, ground_truth);
    return {};
  }
  io::RawlogWriter writer(rawlog, rawlog_options);
  AsRecorded as_recorded;
  sim::SimulatorSource source(world, rig, record, request, std::move(progress),
                              sim::SimulatorSource::Fidelity::kRendered);
  source.Run(
      [&](const io::SourceItem& item) {
        writer.Write(*item.observation);
        io::SourceItem recorded = item;
        recorded.observation = &as_recorded.Copy(*item.observation);
        visit(recorded);
      },
      [&](const io::GroundTruthItem& item) {
        writer.Write(*item.observation);
        if (ground_truth) ground_truth(io::GroundTruthItem{item.entry, &as_recorded.Copy(*item.observation)});
      });
  writer.Commit();
  return {writer.path(), writer.images_dir(), writer.entries(), writer.bytes_written(), writer.image_files(),
          writer.image_bytes()};
}

}  // namespace evermap::eval::internal
