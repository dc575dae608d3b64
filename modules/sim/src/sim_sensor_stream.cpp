#include "sim_sensor_stream.h"

#include <chrono>
#include <exception>

namespace evermap::sim::detail {
namespace {

constexpr size_t kMaxQueued = 256;
constexpr double kLookaheadWallS = 1.0;

// Thrown through Record() to stop it early.
struct Stopped {};

Ticks StampOf(const mrpt::obs::CObservation& o) { return o.timestamp.time_since_epoch().count(); }

}  // namespace

class PacedRecording::Sink final : public ObservationSink {
 public:
  explicit Sink(PacedRecording& owner) : owner_(owner) {}
  void Add(const mrpt::obs::CObservation& observation) override {
    if (!owner_.keep_(observation)) return;
    // The recorder's objects are its own (and reused); keep a copy.
    auto copy = std::dynamic_pointer_cast<mrpt::obs::CObservation>(observation.duplicateGetSmartPtr());
    const Ticks stamp = StampOf(observation);
    std::unique_lock lock(owner_.mutex_);
    for (;;) {
      if (owner_.stop_) throw Stopped{};
      const Ticks now = owner_.simulation_->Now();
      if (owner_.queue_.size() < kMaxQueued && stamp <= now + owner_.lookahead_) break;
      const auto wait = owner_.queue_.size() >= kMaxQueued
                            ? std::chrono::nanoseconds(std::chrono::milliseconds(20))
                            : owner_.simulation_->WallUntil(stamp - owner_.lookahead_);
      owner_.changed_.wait_for(lock, std::max(wait, std::chrono::nanoseconds(std::chrono::milliseconds(1))));
    }
    owner_.queue_.push_back(std::move(copy));
  }

 private:
  PacedRecording& owner_;
};

PacedRecording::PacedRecording(std::shared_ptr<SharedSimulation> simulation, RigOptions rig, RecordOptions record,
                               RecordRequest request, Keep keep)
    : simulation_(std::move(simulation)),
      rig_(std::move(rig)),
      record_(std::move(record)),
      request_(request),
      keep_(std::move(keep)),
      lookahead_(SecondsToTicks(kLookaheadWallS * simulation_->time_factor())),
      thread_([this] { Run(); }) {}

PacedRecording::~PacedRecording() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void PacedRecording::Run() {
  std::optional<std::string> error;
  try {
    Sink sink(*this);
    Record(simulation_->world(), rig_, record_, request_, sink);
  } catch (const Stopped&) {
  } catch (const std::exception& e) {
    error = e.what();
  } catch (...) {
    error = "unknown exception in the simulator";
  }
  const std::lock_guard lock(mutex_);
  error_ = std::move(error);
  done_ = true;
}

std::vector<mrpt::obs::CObservation::Ptr> PacedRecording::TakeDue(Ticks now) {
  std::vector<mrpt::obs::CObservation::Ptr> out;
  {
    const std::lock_guard lock(mutex_);
    while (!queue_.empty() && StampOf(*queue_.front()) <= now) {
      out.push_back(std::move(queue_.front()));
      queue_.pop_front();
    }
    delivered_ += out.size();
  }
  if (!out.empty()) changed_.notify_all();
  return out;
}

bool PacedRecording::finished() const {
  const std::lock_guard lock(mutex_);
  return done_ && queue_.empty();
}

std::optional<std::string> PacedRecording::error() const {
  const std::lock_guard lock(mutex_);
  return error_;
}

std::uint64_t PacedRecording::delivered() const {
  const std::lock_guard lock(mutex_);
  return delivered_;
}

}  // namespace evermap::sim::detail
