#include "evermap/export/feature_place_drawing.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "evermap/temporal/feature_place.h"
#include "evermap/temporal/place_image.h"
#include "legend.h"

namespace evermap::exporting {

cv::Mat DrawPredictedFeatures(const temporal::PlaceImage& image, const temporal::FeaturePlace& place,
                              std::span<const float> p, std::span<const uint32_t> predicted,
                              const std::string& caption, PredictedFeatureCounts* counts) {
  if (auto e = image.Check()) throw std::invalid_argument(*e);
  const size_t n = place.feature_count();
  if (p.size() != n) {
    throw std::invalid_argument("DrawPredictedFeatures: " + std::to_string(p.size()) + " probabilities for " +
                                std::to_string(n) + " features of place \"" + place.name() + "\"");
  }
  std::vector<uint8_t> in_set(n, 0);
  float p_min = 1.0f;
  for (const uint32_t j : predicted) {
    if (j >= n) throw std::invalid_argument("DrawPredictedFeatures: feature index " + std::to_string(j) + " out of range");
    in_set[j] = 1;
    p_min = std::min(p_min, p[j]);
  }
  const cv::Mat wrapped(image.camera.height, image.camera.width, image.channels == 3 ? CV_8UC3 : CV_8UC1,
                        const_cast<uint8_t*>(image.pixels.data()));
  cv::Mat canvas;
  if (image.channels == 3) {
    canvas = wrapped.clone();
  } else {
    cv::cvtColor(wrapped, canvas, cv::COLOR_GRAY2BGR);
  }
  PredictedFeatureCounts local;
  // The others first, so the predicted marks stay on top.
  for (int pass = 0; pass < 2; ++pass) {
    for (size_t j = 0; j < n; ++j) {
      if (static_cast<int>(in_set[j]) != pass) continue;
      const auto pixel = image.camera.BearingToPixel(place.bearings()[j]);
      if (!pixel || !image.camera.InImage(*pixel)) continue;
      const cv::Point at(static_cast<int>(std::lround(pixel->u)), static_cast<int>(std::lround(pixel->v)));
      if (pass == 0) {
        cv::circle(canvas, at, 1, cv::Scalar(0, 0, 255), cv::FILLED, cv::LINE_8);
        ++local.other_drawn;
      } else {
        const double span = std::max(1e-6, 1.0 - static_cast<double>(p_min));
        const double s = std::clamp((static_cast<double>(p[j]) - p_min) / span, 0.0, 1.0);
        // yellow (0, 230, 255) at the lowest predicted p, green (0, 200, 0) at p = 1 (BGR)
        const cv::Scalar colour(0, 230 - 30 * s, 255 * (1 - s));
        cv::circle(canvas, at, 4, colour, 2, cv::LINE_AA);
        ++local.predicted_drawn;
      }
    }
  }
  if (counts != nullptr) *counts = local;
  const std::string line2 =
      std::to_string(local.predicted_drawn) + " predicted: circles, yellow..green = low..high p";
  const std::string line3 = std::to_string(local.other_drawn) + " other stored features: red dots";
  return legend::WithBand(canvas, 56, [&](cv::Mat& out, int top) {
    legend::Text(out, caption, cv::Point(6, top + 16), cv::Scalar(20, 20, 20));
    legend::Text(out, line2, cv::Point(6, top + 32), cv::Scalar(20, 20, 20));
    legend::Text(out, line3, cv::Point(6, top + 48), cv::Scalar(20, 20, 20));
  });
}

}  // namespace evermap::exporting
