// FeaturePlace: building (matching, epipolar filter, timelines, memory
// bound), fitting and prediction (feature_place.h).
#include "evermap/temporal/feature_place.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>
#include <random>

#include <Eigen/Geometry>

#include "evermap/core/error.h"
#include "evermap/core/options.h"
#include "evermap/temporal/frame.h"

namespace evermap::temporal {

namespace {

constexpr double kSecondsPerDay = 86400.0;

// The RANSAC generator of one observation: independent of what was added
// before, reproducible from the seed.
std::mt19937_64 ObservationRng(uint64_t seed, uint64_t observation) {
  return std::mt19937_64(seed ^ ((observation + 1) * 0x9E3779B97F4A7C15ull));
}

}  // namespace

FeaturePlace::FeaturePlace(PlaceDef def) : def_(std::move(def)) {}

bool FeaturePlace::Seen(size_t feature, size_t observation) const {
  const Track& t = tracks_.at(feature);
  if (observation < t.joined || observation >= times_.size()) return false;
  const size_t k = observation - t.joined;
  return (t.bits[k / 64] >> (k % 64)) & 1u;
}

void FeaturePlace::Record(size_t feature, uint32_t observation) {
  Track& t = tracks_[feature];
  const size_t k = observation - t.joined;
  const uint64_t mask = uint64_t{1} << (k % 64);
  if (t.bits[k / 64] & mask) return;
  t.bits[k / 64] |= mask;
  ++t.seen;
  t.last_seen = observation;
}

FeatureObservationSummary FeaturePlace::AddObservation(Ticks stamp, const vision::FeatureSet& features,
                                                       const FeaturePlaceConfig& config) {
  const std::string where = "place \"" + def_.name + "\"";
  if (auto error = features.Check()) throw DataError(where + ": " + *error);
  if (!features.descriptors.is_binary()) {
    throw DataError(where + ": feature places need binary descriptors (Hamming distance)");
  }
  if (!times_.empty() && stamp <= times_.back()) {
    throw DataError(where + ": observation at " + FormatIsoUtc(stamp) + " is not later than the previous one (" +
                    FormatIsoUtc(times_.back()) + ")");
  }
  if (times_.size() >= 0xFFFFFFF0u) throw DataError(where + ": too many observations");
  if (tracks_.empty() && descriptors_.dims() != features.descriptors.dims()) {
    descriptors_ = vision::DescriptorMatrix(vision::DescriptorKind::kBinary, features.descriptors.dims());
  }
  if (descriptors_.dims() != features.descriptors.dims()) {
    throw DataError(where + ": descriptors of " + std::to_string(features.descriptors.dims()) +
                    " bytes, the place holds " + std::to_string(descriptors_.dims()) + "-byte descriptors");
  }
  models_.clear();

  FeatureObservationSummary summary;
  summary.features = static_cast<uint32_t>(features.size());
  const uint32_t e = static_cast<uint32_t>(times_.size());
  const size_t stored = tracks_.size();

  // 1-2: tentative correspondences, epipolar filter.
  const std::vector<vision::Match> matches =
      MatchDescriptors(features.descriptors, descriptors_, config.matching);
  summary.matches = static_cast<uint32_t>(matches.size());
  std::vector<uint8_t> seen_now(stored, 0);
  std::vector<uint8_t> query_used(features.size(), 0);
  Eigen::Matrix3d to_place = Eigen::Matrix3d::Identity();
  if (!matches.empty()) {
    std::vector<Eigen::Vector3d> ref, query;
    ref.reserve(matches.size());
    query.reserve(matches.size());
    for (const vision::Match& m : matches) {
      ref.push_back(bearings_[m.train]);
      query.push_back(features.bearings[m.query]);
    }
    std::mt19937_64 rng = ObservationRng(config.pose.seed, e);
    const vision::RelativePose pose = EstimateRelativePose(ref, query, config.pose, rng);
    summary.pose = pose.status;
    if (pose.ok()) {
      to_place = *pose.rotation;
      for (uint32_t k : pose.inlier_indices) {
        seen_now[matches[k].train] = 1;
        query_used[matches[k].query] = 1;
      }
    }
  }

  // 3: one sample per stored feature.
  times_.push_back(stamp);
  for (Track& t : tracks_) {
    if ((e - t.joined) % 64 == 0) t.bits.push_back(0);
  }
  for (size_t j = 0; j < stored; ++j) {
    if (seen_now[j]) {
      Record(j, e);
      ++summary.verified;
    }
  }

  // 4: near-duplicates are re-observations, the rest joins F_l.
  const double merge_cos = std::cos(config.model.merge_angle_rad);
  for (size_t q = 0; q < features.size(); ++q) {
    if (query_used[q]) continue;
    const Eigen::Vector3d b = (to_place * features.bearings[q]).normalized();
    const std::span<const uint8_t> row = features.descriptors.BinaryRow(q);
    size_t duplicate = stored;
    for (size_t j = 0; j < stored && duplicate == stored; ++j) {
      if (b.dot(bearings_[j]) >= merge_cos &&
          vision::HammingDistance(row, descriptors_.BinaryRow(j)) <= config.model.merge_hamming) {
        duplicate = j;
      }
    }
    if (duplicate < stored) {
      if (!seen_now[duplicate]) {
        seen_now[duplicate] = 1;
        Record(duplicate, e);
        ++summary.merged;
      }
      continue;
    }
    bearings_.push_back(b);
    pixels_.push_back(features.pixels[q]);
    descriptors_.AppendBinary(row);
    tracks_.push_back({e, 1, e, {1}});
    seen_now.push_back(1);
    ++summary.joined;
  }
  summary.pruned = Prune(stamp, config.model, seen_now);
  return summary;
}

uint32_t FeaturePlace::Prune(Ticks stamp, const FeaturePlaceOptions& o, const std::vector<uint8_t>& seen_now) {
  const size_t n = tracks_.size();
  std::vector<uint32_t> keep;
  keep.reserve(n);
  const double limit_s = o.prune_single_after_days * kSecondsPerDay;
  for (uint32_t i = 0; i < n; ++i) {
    const Track& t = tracks_[i];
    const bool stale = o.prune_single_after_days > 0 && t.seen <= 1 &&
                       TicksToSeconds(stamp - times_[t.joined]) > limit_s;
    if (!stale) keep.push_back(i);
  }
  if (keep.size() > static_cast<size_t>(o.max_features)) {
    auto rank = [&](uint32_t a, uint32_t b) {
      const Track &ta = tracks_[a], &tb = tracks_[b];
      if (seen_now[a] != seen_now[b]) return seen_now[a] > seen_now[b];
      if (ta.seen != tb.seen) return ta.seen > tb.seen;
      if (ta.last_seen != tb.last_seen) return ta.last_seen > tb.last_seen;
      if (ta.joined != tb.joined) return ta.joined > tb.joined;
      return a < b;
    };
    std::nth_element(keep.begin(), keep.begin() + o.max_features, keep.end(), rank);
    keep.resize(static_cast<size_t>(o.max_features));
    std::sort(keep.begin(), keep.end());
  }
  if (keep.size() == n) return 0;
  vision::DescriptorMatrix descriptors(vision::DescriptorKind::kBinary, descriptors_.dims());
  descriptors.Reserve(keep.size());
  std::vector<Eigen::Vector3d> bearings;
  std::vector<vision::Pixel> pixels;
  std::vector<Track> tracks;
  bearings.reserve(keep.size());
  pixels.reserve(keep.size());
  tracks.reserve(keep.size());
  for (uint32_t i : keep) {
    descriptors.AppendBinary(descriptors_.BinaryRow(i));
    bearings.push_back(bearings_[i]);
    pixels.push_back(pixels_[i]);
    tracks.push_back(std::move(tracks_[i]));
  }
  descriptors_ = std::move(descriptors);
  bearings_ = std::move(bearings);
  pixels_ = std::move(pixels);
  tracks_ = std::move(tracks);
  return static_cast<uint32_t>(n - keep.size());
}

void FeaturePlace::Fit(const FeaturePlaceOptions& options) {
  config::ThrowIfInvalid(options, "feature place options");
  const size_t n = tracks_.size();
  std::vector<spectral::SpectralArray> models;
  if (times_.empty()) {
    spectral::SpectralArrayBuilder empty(0, options.Spectral(), 0.0);
    for (int k = 0; k <= options.max_order; ++k) models.push_back(empty.Finish(k));
    models_ = std::move(models);
    return;
  }
  spectral::SpectralArrayBuilder builder(n, options.Spectral(), ToUnixSeconds(times_.front()));
  std::vector<spectral::StateValue> batch;
  batch.reserve(n);
  for (uint32_t e = 0; e < times_.size(); ++e) {
    batch.clear();
    for (uint32_t j = 0; j < n; ++j) {
      const Track& t = tracks_[j];
      if (e < t.joined) {
        if (options.absent_before_joining) batch.push_back({j, 0.0});
        continue;
      }
      const uint32_t k = e - t.joined;
      batch.push_back({j, static_cast<double>((t.bits[k / 64] >> (k % 64)) & 1u)});
    }
    builder.Add(ToUnixSeconds(times_[e]), batch);
  }
  for (int k = 0; k <= options.max_order; ++k) models.push_back(builder.Finish(k, 0.0));
  models_ = std::move(models);
}

const spectral::SpectralArray& FeaturePlace::Model(int order) const {
  if (models_.empty()) throw UsageError("place \"" + def_.name + "\": not fitted (call Fit first)");
  if (order < 0 || order > max_order()) {
    throw UsageError("place \"" + def_.name + "\": order " + std::to_string(order) + " outside 0.." +
                     std::to_string(max_order()));
  }
  return models_[static_cast<size_t>(order)];
}

std::vector<float> FeaturePlace::Predict(double t_s, int order) const { return Model(order).PredictAll(t_s); }

std::vector<uint32_t> FeaturePlace::PredictedSet(double t_s, int order, const FeaturePredictionOptions& rule) const {
  const spectral::SpectralArray& model = Model(order);
  if (rule.rule == PredictionRule::kThreshold) return model.AboveThreshold(t_s, rule.threshold);
  std::vector<uint32_t> out;
  for (const spectral::ScoredState& s : model.TopK(t_s, static_cast<size_t>(rule.top_k))) out.push_back(s.state);
  return out;
}

FeaturePlaceMemory FeaturePlace::Memory() const {
  FeaturePlaceMemory m;
  m.features = tracks_.size();
  m.observations = times_.size();
  m.timeline_bytes = times_.capacity() * sizeof(Ticks) + tracks_.capacity() * sizeof(Track);
  for (const Track& t : tracks_) m.timeline_bytes += t.bits.capacity() * sizeof(uint64_t);
  m.feature_bytes = descriptors_.binary_data().size() + bearings_.capacity() * sizeof(Eigen::Vector3d) +
                    pixels_.capacity() * sizeof(vision::Pixel);
  for (const spectral::SpectralArray& a : models_) m.model_bytes += a.MemoryBytes();
  return m;
}

}  // namespace evermap::temporal
