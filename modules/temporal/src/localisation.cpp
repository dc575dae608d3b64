#include "evermap/temporal/localisation.h"

#include <algorithm>

#include "evermap/core/options.h"
#include "evermap/temporal/map_builder.h"
#include "evermap/temporal/place_score.h"
#include "evermap/temporal/spectral_octree.h"

namespace evermap::temporal {

Localiser::Localiser(const TemporalMap& map, RegistrationOptions registration, LocalisationOptions options)
    : map_(map), registration_(registration), options_(options) {
  config::ThrowIfInvalid(registration_, "temporal registration options");
  config::ThrowIfInvalid(options_, "temporal localisation options");
  registration_.max_correction_m = std::min(registration_.max_correction_m, options_.max_offset_m);
  registration_.max_correction_deg = std::min(registration_.max_correction_deg, options_.max_offset_deg);
  for (const PlaceMap& p : map_.places) references_.push_back(std::make_unique<PointIndex>(p.reference_cloud()));
}

Localiser::~Localiser() = default;

std::vector<PlaceObservation> Localiser::Observe(const RangeFrame& frame) const {
  std::vector<PlaceObservation> out(map_.places.size());
  const Cloud robot = frame.PointsOnRobot();
  ScanCells cells;
  for (size_t i = 0; i < map_.places.size(); ++i) {
    const PlaceMap& place = map_.places[i];
    PlaceObservation& o = out[i];
    o.icp = AlignPlanar(*references_[i], robot, Pose2D{}, registration_);
    const Pose2D pose = o.icp.pose;
    const Cloud placed = TransformCloud(robot, pose);
    const Eigen::Vector3f origin = (ToIsometry(pose) * frame.sensor_on_robot.translation()).cast<float>();
    CastScan(place.tree(), origin, placed, {map_.octree.min_range_m, map_.octree.max_range_m}, cells);
    auto add = [&](const KeySet& set, uint8_t occ) {
      for (uint64_t k : set.keys()) {
        const uint32_t c = place.tree().CellAt(UnpackKey(k));
        if (c == kNoCell) continue;
        o.cells.push_back(c);
        o.occupied.push_back(occ);
      }
    };
    add(cells.occupied, 1);
    add(cells.free, 0);
  }
  return out;
}

LocalisationResult Localiser::Score(const std::vector<PlaceObservation>& observed, double t_s, int order) const {
  LocalisationResult r;
  r.scores.resize(observed.size());
  const bool hamming = options_.score == PlaceScoreRule::kHamming;
  std::vector<float> p;
  for (size_t i = 0; i < observed.size(); ++i) {
    const PlaceObservation& o = observed[i];
    PlaceScore& s = r.scores[i];
    p.resize(o.cells.size());
    map_.places[i].PredictCells(t_s, order, o.cells, p);
    s.common = static_cast<uint32_t>(o.cells.size());
    s.mismatches = HammingMismatches(p, o.occupied, options_.occupied_threshold);
    if (s.common < static_cast<uint32_t>(options_.min_common_cells)) continue;
    s.scored = true;
    s.distance = static_cast<double>(s.mismatches) / s.common;
    s.log_likelihood = LogLikelihoodRatio(p, o.occupied, options_.likelihood_floor);
    if (r.best < 0) {
      r.best = static_cast<int>(i);
      continue;
    }
    const PlaceScore& b = r.scores[static_cast<size_t>(r.best)];
    if (hamming ? s.distance < b.distance : s.log_likelihood > b.log_likelihood) r.best = static_cast<int>(i);
  }
  return r;
}

}  // namespace evermap::temporal
