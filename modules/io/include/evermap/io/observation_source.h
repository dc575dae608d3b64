// One source of timestamped MRPT observations for every pipeline (teach,
// daily update, localisation, temporal maps, and the later navigation and
// experiment runners). A rawlog file (rawlog_source.h) and the simulator
// (sim/sim_source.h) implement it; live hardware drivers will too.
//
// Whatever the implementation, Run() applies the same two rules, so the
// pipelines never disagree about what a run contains:
//
// 1. Odometry, one policy. A run carries odometry either as
//    CObservationOdometry (absolute poses) or as CActionRobotMovement2D
//    (increments, the action/sensory-frame rawlogs of most MRPT datasets).
//    Increments are composed from the origin, p(k) = p(k-1) ⊕ Δ(k), with Δ the
//    raw encoder increment when the action was estimated from odometry, else
//    the mean of its pose change, and delivered as a CObservationOdometry
//    (label "ODOMETRY"). Every delivered item carries the latest odometry
//    pose, so consumers never decode odometry themselves. kAuto takes the
//    first kind that appears and ignores the other (counted in the stats).
//
// 2. Ground truth is a side channel. Observations labelled GROUND_TRUTH*
//    (the simulator's true pose and place name), and unlabelled
//    CObservationComment (MRPT does not serialise a comment's label, so the
//    simulator's GROUND_TRUTH_PLACE comments arrive unlabelled from a file)
//    never reach the item visitor; they go to the ground-truth visitor, if the
//    caller gave one. Only evaluation code passes one. It is called in stream
//    order, interleaved with the item visitor, so "the label in force when a
//    frame arrives" is well defined.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "evermap/core/pose2d.h"

namespace mrpt::obs {
class CAction;
class CObservation;
}  // namespace mrpt::obs

namespace evermap::io {

enum class OdometryPolicy { kAuto, kObservations, kActions };

// "auto" | "observations" | "actions"; nullopt otherwise.
std::optional<OdometryPolicy> ParseOdometryPolicy(const std::string& name);
const char* OdometryPolicyName(OdometryPolicy policy);

// One observation as a pipeline sees it. The pointers are valid during the
// visitor call only.
struct SourceItem {
  uint64_t entry = 0;  // rawlog entry / simulator step the observation came from
  const mrpt::obs::CObservation* observation = nullptr;  // never null, never ground truth
  std::optional<Pose2D> odometry;  // latest odometry pose (after this item, if it is odometry)
};

struct GroundTruthItem {
  uint64_t entry = 0;
  const mrpt::obs::CObservation* observation = nullptr;
};

using ItemVisitor = std::function<void(const SourceItem&)>;
using GroundTruthVisitor = std::function<void(const GroundTruthItem&)>;

struct SourceStats {
  uint64_t items = 0;             // delivered to the item visitor (odometry included)
  uint64_t odometry = 0;          // odometry updates applied
  uint64_t odometry_ignored = 0;  // odometry of the kind the policy does not use
  uint64_t ground_truth = 0;      // observations kept from the pipelines
  OdometryPolicy used = OdometryPolicy::kAuto;  // the kind in force (kAuto: none seen)
};

// True for the observations that only evaluation may read (rule 2).
bool IsGroundTruth(const mrpt::obs::CObservation& observation);

class ObservationSource {
 public:
  virtual ~ObservationSource() = default;

  // For messages: the file path, "simulator (office, patrol)", ...
  virtual std::string Name() const = 0;

  // Streams the whole run once, in order (`visit` must not be empty;
  // `ground_truth` may be). Exceptions of the visitors and of the
  // implementation (DataError / IoError naming the source) propagate.
  SourceStats Run(const ItemVisitor& visit, const GroundTruthVisitor& ground_truth = {});

  void set_odometry_policy(OdometryPolicy policy) { policy_ = policy; }
  OdometryPolicy odometry_policy() const { return policy_; }

  // What an implementation produces, in stream order, before the rules.
  class Emitter {
   public:
    virtual ~Emitter() = default;
    virtual void Observation(uint64_t entry, const mrpt::obs::CObservation& observation) = 0;
    virtual void Action(uint64_t entry, const mrpt::obs::CAction& action) = 0;
  };

 protected:
  // Emits the whole run once, in order (called by Run()).
  virtual void Produce(Emitter& out) = 0;

 private:
  OdometryPolicy policy_ = OdometryPolicy::kAuto;
};

}  // namespace evermap::io
