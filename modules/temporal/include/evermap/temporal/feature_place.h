// The spectral feature set of one place (Krajník et al., "Long-term
// topological localisation for service robots in dynamic environments using
// spectral maps", IROS 2014, §IV-B): every feature f_j ever seen at place l
// (F_l) with its bearing, image position and descriptor, and its visibility
// timeline s_j(t) over the place's observation times, modelled with the
// non-uniform FreMEn model (spectral/nonuniform_model.h) so that the
// features likely visible at any time t can be predicted.
//
// Building (AddObservation(t, V(t))), as the paper:
//  1. tentative correspondences: V(t)'s descriptors matched to F_l's
//     (vision::MatchDescriptors: ratio test, mutual check);
//  2. epipolar filter: the correspondences' bearings go through
//     vision::EstimateRelativePose (planar 2-point RANSAC by default); only
//     its inliers count, and only if the pose is accepted (ok());
//  3. the place's timeline gets one sample per stored feature: 1 if it is an
//     inlier, 0 if not. Times the place was not observed are gaps: the
//     timelines hold the place's own observation times only, never 0s for
//     the robot being elsewhere;
//  4. unmatched features of V(t) join F_l, with their bearing rotated into
//     the place frame by the estimated rotation (so F_l stays in one frame),
//     unless one is a near-duplicate of a stored feature (descriptor within
//     merge_hamming bits and bearing within merge_angle of it): then that
//     feature is taken as re-observed and records a 1 instead (a repeated
//     detection must not grow F_l nor count as a miss).
// A feature that joins at the place's k-th observation was, by the paper's
// reading, absent before: with absent_before_joining (default) the earlier
// observations count as 0 samples when fitting. They are not stored: the
// joining index says where its stored timeline starts.
//
// Memory (bounded, reported by Memory()): per feature 1 bit per place
// observation since it joined, plus 32 descriptor bytes, bearing, pixel and
// counters (~80 bytes); per observation 8 bytes of time. After every
// observation:
//  - a feature seen only once (when it joined) and not again within
//    prune_single_after_days of joining is dropped (transient clutter:
//    people, reflections);
//  - if more than max_features remain, the place keeps the max_features
//    ranked first by (seen at this observation, times seen, last seen,
//    joined later), so the set never exceeds the cap and the features of the
//    current view always survive it when |V(t)| <= max_features.
// Long records grow by 1 bit per feature per observation (a year of 10-minute
// observations at 5000 features: 33 MB per place).
//
// Fitting (Fit): one spectral::SpectralArrayBuilder over the features, fed the
// observations in time order, fitted at every order 0..max_order (order 0:
// the mean visibility, the static map). Because components are selected by
// decreasing magnitude the order-k model equals the first k components of a
// higher order's; storing one array per order costs 8 bytes per component and
// keeps prediction a single pass (SpectralArray::PredictAll/TopK).
//
// Prediction (after Fit; AddObservation invalidates the models): p_j(t) of
// every feature, and the predicted set at t: p_j(t) >= threshold or the k
// most probable (FeaturePredictionOptions).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "evermap/core/time.h"
#include "evermap/spectral/spectral_array.h"
#include "evermap/temporal/feature_place_options.h"
#include "evermap/temporal/place_map.h"
#include "evermap/vision/feature_set.h"

namespace evermap::temporal {

// What one observation did to a place.
struct FeatureObservationSummary {
  uint32_t features = 0;  // |V(t)|
  uint32_t matches = 0;   // tentative descriptor correspondences with F_l
  uint32_t verified = 0;  // of them epipolar inliers: those features record a 1
  uint32_t merged = 0;    // unmatched near-duplicates of a stored feature (recorded 1)
  uint32_t joined = 0;    // new features added to F_l
  uint32_t pruned = 0;    // features dropped by the memory bound
  vision::PoseStatus pose = vision::PoseStatus::kTooFewMatches;
};

// Bytes held by one place, by part.
struct FeaturePlaceMemory {
  size_t features = 0;
  size_t observations = 0;
  size_t timeline_bytes = 0;    // visibility bits, counters, observation times
  size_t feature_bytes = 0;     // descriptors, bearings, pixels
  size_t model_bytes = 0;       // fitted spectral arrays (all orders)
  size_t total() const { return timeline_bytes + feature_bytes + model_bytes; }
};

class FeaturePlace {
 public:
  explicit FeaturePlace(PlaceDef def = {});

  const PlaceDef& def() const { return def_; }
  const std::string& name() const { return def_.name; }
  size_t feature_count() const { return tracks_.size(); }
  size_t observation_count() const { return times_.size(); }
  std::span<const Ticks> observation_times() const { return times_; }
  // Row i belongs to feature i (binary descriptors; kind and length are
  // those of the first observation).
  const vision::DescriptorMatrix& descriptors() const { return descriptors_; }
  // Unit bearings in the place frame (the frame of the place's first
  // observation) and the image position each feature had when it joined.
  std::span<const Eigen::Vector3d> bearings() const { return bearings_; }
  std::span<const vision::Pixel> pixels() const { return pixels_; }
  // Observation index at which feature i joined, and how often it was seen.
  uint32_t JoinedAt(size_t feature) const { return tracks_.at(feature).joined; }
  uint32_t SeenCount(size_t feature) const { return tracks_.at(feature).seen; }
  // Its stored sample at observation `observation` (false before joining).
  bool Seen(size_t feature, size_t observation) const;

  // One observation V(t) of this place (steps 1-4 and the memory bound
  // above). DataError naming the place if the features break their
  // invariant (vision::FeatureSet::Check), are not binary, differ in
  // descriptor length from the stored ones, or `stamp` is not later than the
  // previous observation. `config.model` gives the memory bound; matching and
  // pose the steps 1-2. Deterministic: the RANSAC generator is seeded from
  // config.pose.seed and the observation index.
  FeatureObservationSummary AddObservation(Ticks stamp, const vision::FeatureSet& features,
                                           const FeaturePlaceConfig& config);

  // Fits every feature at orders 0..options.max_order (ConfigError for
  // invalid options). A place without observations fits to no features.
  void Fit(const FeaturePlaceOptions& options);
  bool fitted() const { return !models_.empty(); }
  int max_order() const { return static_cast<int>(models_.size()) - 1; }
  // The fitted model of one order (UsageError if not fitted or order
  // outside 0..max_order(), as for the functions below).
  const spectral::SpectralArray& Model(int order) const;

  // p_j(t) of every feature (t in Unix seconds, as ToUnixSeconds).
  std::vector<float> Predict(double t_s, int order) const;
  // The predicted set at t: with rule threshold the features with
  // p(t) >= threshold, increasing index; with top_k the k most probable,
  // most probable first (ties: lower index).
  std::vector<uint32_t> PredictedSet(double t_s, int order, const FeaturePredictionOptions& rule) const;

  FeaturePlaceMemory Memory() const;

 private:
  friend struct FeaturePlaceCodec;
  struct Track {
    uint32_t joined = 0;     // observation index
    uint32_t seen = 0;       // set bits
    uint32_t last_seen = 0;  // observation index of the last set bit
    std::vector<uint64_t> bits;  // bit k: seen at observation joined + k
  };
  void Record(size_t feature, uint32_t observation);
  uint32_t Prune(Ticks stamp, const FeaturePlaceOptions& options, const std::vector<uint8_t>& seen_now);

  PlaceDef def_;
  std::vector<Ticks> times_;
  vision::DescriptorMatrix descriptors_;
  std::vector<Eigen::Vector3d> bearings_;
  std::vector<vision::Pixel> pixels_;
  std::vector<Track> tracks_;
  std::vector<spectral::SpectralArray> models_;  // by order; empty: not fitted
};

}  // namespace evermap::temporal
