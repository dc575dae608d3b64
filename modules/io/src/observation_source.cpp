#include "evermap/io/observation_source.h"

#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservationComment.h>
#include <mrpt/obs/CObservationOdometry.h>

#include <stdexcept>

namespace evermap::io {
namespace {

// Applies the odometry policy and the ground-truth rule to what a source
// produces, forwarding the result to the caller's visitors.
class Filter final : public ObservationSource::Emitter {
 public:
  Filter(OdometryPolicy policy, const ItemVisitor& visit, const GroundTruthVisitor& ground_truth)
      : visit_(visit), ground_truth_(ground_truth) {
    stats_.used = policy;
  }

  void Observation(uint64_t entry, const mrpt::obs::CObservation& obs) override {
    if (IsGroundTruth(obs)) {
      ++stats_.ground_truth;
      if (ground_truth_) ground_truth_(GroundTruthItem{entry, &obs});
      return;
    }
    if (const auto* odo = dynamic_cast<const mrpt::obs::CObservationOdometry*>(&obs)) {
      if (!Accept(OdometryPolicy::kObservations)) return;
      odometry_ = Pose2D{odo->odometry.x(), odo->odometry.y(), odo->odometry.phi()};
      ++stats_.odometry;
    }
    Deliver(entry, obs);
  }

  void Action(uint64_t entry, const mrpt::obs::CAction& action) override {
    const auto* move = dynamic_cast<const mrpt::obs::CActionRobotMovement2D*>(&action);
    if (move == nullptr || !Accept(OdometryPolicy::kActions)) return;
    mrpt::poses::CPose2D d = move->rawOdometryIncrementReading;
    if (move->estimationMethod != mrpt::obs::CActionRobotMovement2D::emOdometry && move->poseChange) {
      d = move->poseChange->getMeanVal();
    }
    odometry_ = Compose(odometry_.value_or(Pose2D{}), Pose2D{d.x(), d.y(), d.phi()});
    ++stats_.odometry;
    mrpt::obs::CObservationOdometry as_observation;
    as_observation.sensorLabel = "ODOMETRY";
    as_observation.timestamp = action.timestamp;
    as_observation.odometry = mrpt::poses::CPose2D(odometry_->x, odometry_->y, odometry_->yaw);
    Deliver(entry, as_observation);
  }

  const SourceStats& stats() const { return stats_; }

 private:
  // Whether odometry of `kind` is used; kAuto settles on the first kind seen.
  bool Accept(OdometryPolicy kind) {
    if (stats_.used == OdometryPolicy::kAuto) stats_.used = kind;
    if (stats_.used == kind) return true;
    ++stats_.odometry_ignored;
    return false;
  }

  void Deliver(uint64_t entry, const mrpt::obs::CObservation& obs) {
    ++stats_.items;
    visit_(SourceItem{entry, &obs, odometry_});
  }

  const ItemVisitor& visit_;
  const GroundTruthVisitor& ground_truth_;
  std::optional<Pose2D> odometry_;
  SourceStats stats_;
};

}  // namespace

std::optional<OdometryPolicy> ParseOdometryPolicy(const std::string& name) {
  if (name == "auto") return OdometryPolicy::kAuto;
  if (name == "observations") return OdometryPolicy::kObservations;
  if (name == "actions") return OdometryPolicy::kActions;
  return std::nullopt;
}

const char* OdometryPolicyName(OdometryPolicy policy) {
  switch (policy) {
    case OdometryPolicy::kObservations: return "observations";
    case OdometryPolicy::kActions: return "actions";
    case OdometryPolicy::kAuto: break;
  }
  return "auto";
}

bool IsGroundTruth(const mrpt::obs::CObservation& obs) {
  if (obs.sensorLabel.rfind("GROUND_TRUTH", 0) == 0) return true;
  return obs.sensorLabel.empty() && dynamic_cast<const mrpt::obs::CObservationComment*>(&obs) != nullptr;
}

SourceStats ObservationSource::Run(const ItemVisitor& visit, const GroundTruthVisitor& ground_truth) {
  if (!visit) throw std::invalid_argument("ObservationSource::Run: no item visitor");
  Filter filter(policy_, visit, ground_truth);
  Produce(filter);
  return filter.stats();
}

}  // namespace evermap::io
