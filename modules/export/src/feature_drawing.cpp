#include "evermap/export/feature_drawing.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "evermap/vision/spherical_view.h"

namespace evermap::exporting {
namespace {

// Blue (f = 0, weak) to red (f = 1, strong), by response rank.
cv::Scalar RankColour(double f) {
  const double r = std::clamp(1.5 - std::abs(4 * f - 3), 0.0, 1.0);
  const double g = std::clamp(1.5 - std::abs(4 * f - 2), 0.0, 1.0);
  const double b = std::clamp(1.5 - std::abs(4 * f - 1), 0.0, 1.0);
  return cv::Scalar(255 * b, 255 * g, 255 * r);
}

}  // namespace

cv::Mat DrawFeatures(const cv::Mat& image, const vision::SphericalView& view) {
  cv::Mat drawn = image.clone();
  std::vector<size_t> order(view.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t x, size_t y) {
    return view.keypoints()[x].response < view.keypoints()[y].response;
  });
  for (size_t rank = 0; rank < order.size(); ++rank) {
    const vision::ViewKeypoint& k = view.keypoints()[order[rank]];
    const double f = order.size() > 1 ? double(rank) / double(order.size() - 1) : 1.0;
    const cv::Point centre(static_cast<int>(std::lround(k.pixel.u)), static_cast<int>(std::lround(k.pixel.v)));
    const int radius = std::max(2, static_cast<int>(std::lround(k.size_px / 2)));
    cv::circle(drawn, centre, radius, RankColour(f), 1, cv::LINE_AA);
  }
  return drawn;
}

}  // namespace evermap::exporting
