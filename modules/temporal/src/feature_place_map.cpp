#include "evermap/temporal/feature_place_map.h"

#include <random>

#include "evermap/core/error.h"
#include "evermap/core/options.h"

namespace evermap::temporal {

FeaturePlaceMap::FeaturePlaceMap(FeaturePlaceConfig config) : config_(std::move(config)) {
  config::ThrowIfInvalid(config_, "feature place options");
}

void FeaturePlaceMap::SetRuntimeOptions(const FeaturePlaceConfig& config) {
  FeaturePlaceConfig c = config;
  c.model = config_.model;
  config::ThrowIfInvalid(c, "feature place options");
  config_ = std::move(c);
}

int FeaturePlaceMap::IndexOf(const std::string& name) const {
  for (size_t i = 0; i < places_.size(); ++i) {
    if (places_[i].name() == name) return static_cast<int>(i);
  }
  return -1;
}

const FeaturePlace* FeaturePlaceMap::Find(const std::string& name) const {
  const int i = IndexOf(name);
  return i < 0 ? nullptr : &places_[static_cast<size_t>(i)];
}

size_t FeaturePlaceMap::AddPlace(PlaceDef def) {
  if (def.name.empty()) throw UsageError("feature place map: empty place name");
  if (IndexOf(def.name) >= 0) throw UsageError("feature place map: duplicate place \"" + def.name + "\"");
  places_.emplace_back(std::move(def));
  return places_.size() - 1;
}

FeatureObservationSummary FeaturePlaceMap::AddObservation(size_t place, Ticks stamp,
                                                          const vision::FeatureSet& features) {
  return places_.at(place).AddObservation(stamp, features, config_);
}

void FeaturePlaceMap::Fit() {
  for (FeaturePlace& p : places_) p.Fit(config_.model);
}

bool FeaturePlaceMap::fitted() const {
  for (const FeaturePlace& p : places_) {
    if (!p.fitted()) return false;
  }
  return true;
}

FeatureLocalisation FeaturePlaceMap::Localise(const vision::FeatureSet& features, double t_s, int order) const {
  if (auto error = features.Check()) throw DataError("localisation: " + *error);
  FeatureLocalisation result;
  result.scores.resize(places_.size());
  std::vector<Eigen::Vector3d> ref, query;
  for (size_t i = 0; i < places_.size(); ++i) {
    const FeaturePlace& place = places_[i];
    FeaturePlaceScore& score = result.scores[i];
    const std::vector<uint32_t> set = place.PredictedSet(t_s, order, config_.prediction);
    score.predicted = static_cast<uint32_t>(set.size());
    if (set.empty() || features.empty()) continue;
    vision::DescriptorMatrix predicted(place.descriptors().kind(), place.descriptors().dims());
    predicted.Reserve(set.size());
    for (uint32_t j : set) predicted.AppendBinary(place.descriptors().BinaryRow(j));
    const std::vector<vision::Match> matches = MatchDescriptors(features.descriptors, predicted, config_.matching);
    score.matches = static_cast<uint32_t>(matches.size());
    if (matches.empty()) continue;
    ref.clear();
    query.clear();
    for (const vision::Match& m : matches) {
      ref.push_back(place.bearings()[set[m.train]]);
      query.push_back(features.bearings[m.query]);
    }
    std::mt19937_64 rng(config_.pose.seed);
    const vision::RelativePose pose = EstimateRelativePose(ref, query, config_.pose, rng);
    score.pose = pose.status;
    score.verified = static_cast<uint32_t>(std::max(pose.inliers, 0));
  }
  // Step 5: the most verified correspondences, then the most tentative ones
  // (ties: the lower index).
  for (size_t i = 0; i < places_.size(); ++i) {
    const FeaturePlaceScore& s = result.scores[i];
    if (s.verified == 0 && s.matches == 0) continue;
    if (result.best < 0) {
      result.best = static_cast<int>(i);
      continue;
    }
    const FeaturePlaceScore& b = result.scores[static_cast<size_t>(result.best)];
    if (s.verified > b.verified || (s.verified == b.verified && s.matches > b.matches)) {
      result.best = static_cast<int>(i);
    }
  }
  if (result.best >= 0) result.verified = result.scores[static_cast<size_t>(result.best)].verified > 0;
  return result;
}

}  // namespace evermap::temporal
