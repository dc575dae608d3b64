// Streaming a simulated run into the pipelines and, optionally, into a
// rawlog at the same time (`experiment table1 --keep-rawlogs`). Private to
// eval.
//
// Without a rawlog this is SimulatorSource::Run as recorded (kAsRecorded).
// With one, the source streams the rendered observations (kRendered); each
// is written to the rawlog (external JPEG images: the bytes MRPT would
// embed, io/rawlog_writer.h) and then passed through MRPT's serialisation in
// memory exactly as kAsRecorded does, so the pipelines see the same bytes
// either way and reading the rawlog back gives them too. Ground truth goes
// to the rawlog and to `ground_truth`, in stream order.
#pragma once

#include <string>

#include "evermap/eval/table1_experiment.h"
#include "evermap/io/observation_source.h"
#include "evermap/io/rawlog_writer.h"
#include "evermap/sim/sim_source.h"

namespace evermap::eval::internal {

// Runs the recording request through `visit` / `ground_truth` (either may
// not be empty: `visit` must not). `rawlog` empty: no file. The rawlog is
// committed only when the whole run succeeded (io::RawlogWriter's rules:
// never replaces a file or images folder). Returns the rawlog's figures
// (empty path without one).
KeptRawlog StreamRun(const sim::World& world, const sim::RigOptions& rig, const sim::RecordOptions& record,
                            const sim::RecordRequest& request, std::function<void(double)> progress,
                            const std::string& rawlog, const io::RawlogWriterOptions& rawlog_options,
                            const io::ItemVisitor& visit, const io::GroundTruthVisitor& ground_truth);

}  // namespace evermap::eval::internal
