#include "legend.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace evermap::exporting::legend {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kFontScale = 0.4;

}  // namespace

void Text(cv::Mat& image, const std::string& text, cv::Point origin, const cv::Scalar& colour) {
  cv::putText(image, text, origin, kFont, kFontScale, colour, 1, cv::LINE_AA);
}

void LineSample(cv::Mat& image, cv::Point at, const cv::Scalar& colour, int thickness, const std::string& label,
                const cv::Scalar& text_colour) {
  cv::line(image, at, at + cv::Point(24, 0), colour, thickness);
  Text(image, label, at + cv::Point(30, 4), text_colour);
}

int Swatch(cv::Mat& image, int x, int y, const cv::Vec3b& colour, const std::string& label) {
  cv::rectangle(image, cv::Rect(x, y, 14, 14), cv::Scalar(colour[0], colour[1], colour[2]), cv::FILLED);
  cv::rectangle(image, cv::Rect(x, y, 14, 14), cv::Scalar(200, 200, 200), 1);
  Text(image, label, cv::Point(x + 18, y + 12), cv::Scalar(20, 20, 20));
  int baseline = 0;
  return x + 18 + cv::getTextSize(label, kFont, kFontScale, 1, &baseline).width + 12;
}

cv::Mat WithBand(const cv::Mat& image, int band_rows, const std::function<void(cv::Mat&, int)>& draw) {
  const int width = std::max(image.cols, 420);
  cv::Mat out(image.rows + band_rows, width, CV_8UC3, cv::Scalar(255, 255, 255));
  image.copyTo(out(cv::Rect(0, 0, image.cols, image.rows)));
  draw(out, image.rows);
  return out;
}

}  // namespace evermap::exporting::legend
