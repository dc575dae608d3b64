// The features of a panorama drawn on it, for people to inspect a detector:
// every keypoint of the view as a circle of its patch diameter (at least
// 2 px radius) at its pixel, coloured by response rank from blue (weakest)
// over green to red (strongest); stronger features are drawn over weaker
// ones. OpenCV stays out of this header (cv::Mat is only declared; write
// the result with image_file.h).
#pragma once

namespace cv {
class Mat;
}

namespace evermap::vision {
class SphericalView;
}

namespace evermap::exporting {

// A copy of `image` (8-bit BGR, the panorama the view was extracted from)
// with the features of `view` drawn on it.
cv::Mat DrawFeatures(const cv::Mat& image, const vision::SphericalView& view);

}  // namespace evermap::exporting
