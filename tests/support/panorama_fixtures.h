// Panorama-like test images built from real photos shipped with mrpt-common
// (/usr/share/mrpt/datasets): photos resized to 320 rows and laid side by
// side into a 1024 x 320 grey image, plus exact circular shifts of it.
// Library evermap::test_panoramas (tests/support/CMakeLists.txt).
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "evermap/vision/image_view.h"

namespace evermap::vision::testing {

inline constexpr int kPanoWidth = 1024;
inline constexpr int kPanoHeight = 320;

// Files under kMrptDatasets, laid left to right (cropped at 1024 columns).
cv::Mat MakePanorama(const std::vector<std::string>& dataset_files);
// The two standard test panoramas (different photos).
cv::Mat PanoramaA();
cv::Mat PanoramaB();

// shifted(:, (u + dx) mod W) = image(:, u): the view after a yaw of
// +2 pi dx / W (the scene moves right; see equirect_camera.h).
cv::Mat ShiftColumns(const cv::Mat& image, int dx);

// Non-owning view of a continuous 8-bit grey or BGR cv::Mat.
ImageView View(const cv::Mat& image);

}  // namespace evermap::vision::testing
