#include "panorama_fixtures.h"

#include <cassert>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "test_files.h"

namespace evermap::vision::testing {

cv::Mat MakePanorama(const std::vector<std::string>& dataset_files) {
  cv::Mat pano(kPanoHeight, kPanoWidth, CV_8UC1, cv::Scalar(0));
  int x = 0;
  for (const std::string& name : dataset_files) {
    const std::string path = (evermap::testing::kMrptDatasets / name).string();
    const cv::Mat photo = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (photo.empty()) throw std::runtime_error("cannot read test image " + path);
    const int w = static_cast<int>(std::lround(photo.cols * double(kPanoHeight) / photo.rows));
    cv::Mat resized;
    cv::resize(photo, resized, cv::Size(w, kPanoHeight), 0, 0, cv::INTER_AREA);
    const int take = std::min(w, kPanoWidth - x);
    resized(cv::Rect(0, 0, take, kPanoHeight)).copyTo(pano(cv::Rect(x, 0, take, kPanoHeight)));
    x += take;
    if (x >= kPanoWidth) break;
  }
  return pano;
}

cv::Mat PanoramaA() {
  return MakePanorama({"stereo-calib/0_left.jpg", "sample-texture-terrain.jpg",
                       "stereo-calib/2_right.jpg"});
}

cv::Mat PanoramaB() {
  return MakePanorama({"stereo-calib/1_right.jpg", "sample-texture-corners.jpg",
                       "stereo-calib/3_left.jpg"});
}

cv::Mat ShiftColumns(const cv::Mat& image, int dx) {
  const int w = image.cols;
  dx = ((dx % w) + w) % w;
  cv::Mat out(image.size(), image.type());
  if (dx == 0) {
    image.copyTo(out);
    return out;
  }
  image(cv::Rect(0, 0, w - dx, image.rows)).copyTo(out(cv::Rect(dx, 0, w - dx, image.rows)));
  image(cv::Rect(w - dx, 0, dx, image.rows)).copyTo(out(cv::Rect(0, 0, dx, image.rows)));
  return out;
}

ImageView View(const cv::Mat& image) {
  assert(image.depth() == CV_8U && (image.channels() == 1 || image.channels() == 3));
  return {image.data, image.cols, image.rows, image.channels(), image.step[0]};
}

}  // namespace evermap::vision::testing
