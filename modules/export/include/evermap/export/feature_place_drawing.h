// The predicted features of a spectral feature place drawn on the place's
// last image (`evermap places predict --png`), for people to see what a
// place is expected to look like at a time t.
//
// Every stored feature of the place whose bearing (place frame: the frame of
// the place's first observation) projects into the image with the image's
// intrinsics is drawn at that pixel: a feature of the predicted set as a
// circle of radius 4 px coloured by its p(t) from yellow (the lowest
// predicted) to green (p = 1), the others as a 1 px red dot. The last image
// was taken from close to the place pose (within the patrol's offsets), so
// the marks sit within a few pixels of the features (a drawing, not a
// registration). A 56-row legend band below says what is drawn. The result is
// 8-bit BGR, at least 420 px wide (legend.h); same input, same pixels.
#pragma once

#include <span>
#include <string>

namespace cv {
class Mat;
}

namespace evermap::temporal {
class FeaturePlace;
struct PlaceImage;
}  // namespace evermap::temporal

namespace evermap::exporting {

struct PredictedFeatureCounts {
  size_t predicted_drawn = 0;  // predicted features inside the image
  size_t other_drawn = 0;      // the other stored features inside the image
};

// `p` holds p(t) of every feature (FeaturePlace::Predict), `predicted` the
// indices of the predicted set (FeaturePlace::PredictedSet); `caption` is
// the legend's first line. std::invalid_argument if p does not have one
// value per feature or an index is out of range; the image must pass
// PlaceImage::Check (std::invalid_argument otherwise).
cv::Mat DrawPredictedFeatures(const temporal::PlaceImage& image, const temporal::FeaturePlace& place,
                              std::span<const float> p, std::span<const uint32_t> predicted,
                              const std::string& caption, PredictedFeatureCounts* counts = nullptr);

}  // namespace evermap::exporting
