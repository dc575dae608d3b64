#include "run_capture.h"

namespace evermap::eval::detail {

RunCapture::RunCapture(std::string name, const std::string& rawlog, bool keep) : name_(std::move(name)), keep_(keep) {
  if (!rawlog.empty()) writer_ = std::make_unique<io::RawlogWriter>(rawlog);
}

void RunCapture::Add(const mrpt::obs::CObservation& observation) {
  if (writer_) writer_->Write(observation);
  if (!keep_) return;
  observations_.push_back(std::dynamic_pointer_cast<mrpt::obs::CObservation>(observation.duplicateGetSmartPtr()));
}

void RunCapture::Commit() {
  if (writer_) writer_->Commit();
}

void RunCapture::Produce(Emitter& out) {
  for (size_t i = 0; i < observations_.size(); ++i) out.Observation(i, *observations_[i]);
}

}  // namespace evermap::eval::detail
