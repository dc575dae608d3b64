#include "rawlog_forms.h"

#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CSensoryFrame.h>

#include "evermap/io/observation_source.h"
#include "evermap/io/rawlog_source.h"
#include "evermap/io/rawlog_writer.h"

namespace evermap::testing {

uint64_t WriteAsActionRawlog(const std::filesystem::path& in, const std::filesystem::path& out) {
  io::RawlogSource source(in.string());
  source.set_odometry_policy(io::OdometryPolicy::kObservations);
  io::RawlogWriter writer(out.string());
  mrpt::obs::CSensoryFrame frame;
  mrpt::poses::CPose2D last;  // the origin
  uint64_t actions = 0;
  auto keep = [&](const mrpt::obs::CObservation& o) {
    frame.push_back(std::dynamic_pointer_cast<mrpt::obs::CObservation>(o.duplicateGetSmartPtr()));
  };
  auto flush = [&] {
    if (frame.size() == 0) return;
    writer.Write(frame);
    frame.clear();
  };
  source.Run(
      [&](const io::SourceItem& item) {
        const auto* odo = dynamic_cast<const mrpt::obs::CObservationOdometry*>(item.observation);
        if (odo == nullptr) return keep(*item.observation);
        flush();
        mrpt::obs::CActionRobotMovement2D move;
        move.computeFromOdometry(odo->odometry - last, mrpt::obs::CActionRobotMovement2D::TMotionModelOptions());
        move.timestamp = odo->timestamp;
        mrpt::obs::CActionCollection collection;
        collection.insert(move);
        writer.Write(collection);
        last = odo->odometry;
        ++actions;
      },
      [&](const io::GroundTruthItem& truth) { keep(*truth.observation); });
  flush();
  writer.Commit();
  return actions;
}

}  // namespace evermap::testing
