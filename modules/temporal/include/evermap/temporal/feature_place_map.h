// Place recognition by spectral feature maps (Krajník et al., IROS 2014,
// §IV-B): the places of a site, each a FeaturePlace, and localisation of
// one image against their sets predicted at the image's time.
//
// Localise(V, t, order), for every place l:
//  1. the predicted set F_l(t): p_j(t) >= threshold or the k most probable
//     (FeaturePredictionOptions) from the order-`order` models (0: static);
//  2. V's descriptors matched to the predicted set's (MatchDescriptors);
//  3. the correspondences filtered by epipolar geometry
//     (EstimateRelativePose, the generator seeded from pose.seed for every
//     place, so a score does not depend on the other places);
//  4. the similarity of l is the number of verified correspondences (the
//     pose's inliers, also when too few to accept the pose, as
//     map::SimilarityOf counts them);
//  5. the place with the most verified correspondences wins; among places
//     with as many (in particular when none verifies any) the one with the
//     most tentative correspondences (ties: the lower index); none if no
//     place has a single tentative correspondence.
// Why step 5 goes beyond the paper: the epipolar filter cannot run on fewer
// than min_matches correspondences or on fewer than min_inliers distinct
// bearings, and in views with little texture (a printer, a kitchen wall, any
// place at night: 16-35 ORB features an image in the simulated office) it
// fails at every place, the right one included. Then the paper's rule
// answers none although the right place holds most of the tentative
// correspondences (9-17 against at most 4 elsewhere). In Table I (a week's
// training, 1152 test images a day) the paper's rule left 176 images of
// the next day unanswered with the static map and 132 at order 2, none of
// them at a wrong place; with step 5, 37 and 12 are wrong, nearly all at
// the entrance at night (a closed door: 0-12 features, at most 2 tentative
// correspondences anywhere). Verified correspondences still always outrank
// tentative ones.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "evermap/temporal/feature_place.h"

namespace evermap::temporal {

struct FeaturePlaceScore {
  uint32_t predicted = 0;  // |F_l(t)|
  uint32_t matches = 0;    // tentative correspondences
  uint32_t verified = 0;   // epipolar inliers: the similarity
  vision::PoseStatus pose = vision::PoseStatus::kTooFewMatches;
};

struct FeatureLocalisation {
  int best = -1;  // place index; -1 if no place has a tentative correspondence
  bool verified = false;  // the winner has verified correspondences (else chosen by tentative ones)
  std::vector<FeaturePlaceScore> scores;  // by place
};

class FeaturePlaceMap {
 public:
  // ConfigError naming the section if `config` is invalid.
  explicit FeaturePlaceMap(FeaturePlaceConfig config = {});

  const FeaturePlaceConfig& config() const { return config_; }
  // Replaces the options used at run time (prediction, matching, pose,
  // image features), keeping the model options the places were built with.
  // ConfigError if invalid.
  void SetRuntimeOptions(const FeaturePlaceConfig& config);

  const std::vector<FeaturePlace>& places() const { return places_; }
  size_t size() const { return places_.size(); }
  const FeaturePlace& place(size_t i) const { return places_.at(i); }
  // Index of the place named `name`, or -1.
  int IndexOf(const std::string& name) const;
  const FeaturePlace* Find(const std::string& name) const;

  // Adds an empty place and returns its index. UsageError for an empty or
  // duplicate name.
  size_t AddPlace(PlaceDef def);
  // FeaturePlace::AddObservation with the map's options.
  FeatureObservationSummary AddObservation(size_t place, Ticks stamp, const vision::FeatureSet& features);
  // Fits every place with the map's model options.
  void Fit();
  bool fitted() const;

  // Scores every place (steps 1-4). UsageError unless fitted() and order is
  // in 0..config().model.max_order; DataError for features breaking their
  // invariant or with descriptors the places cannot compare.
  FeatureLocalisation Localise(const vision::FeatureSet& features, double t_s, int order) const;

 private:
  friend struct FeaturePlaceMapCodec;
  FeaturePlaceConfig config_;
  std::vector<FeaturePlace> places_;
};

}  // namespace evermap::temporal
