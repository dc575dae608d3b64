// Legends of the PNG exports (map top view, temporal slice and dynamics
// images), drawn with OpenCV in one font: Hershey simplex at 0.4, 1 px,
// anti-aliased. Internal to the export module.
#pragma once

#include <functional>
#include <string>

#include <opencv2/core.hpp>

namespace evermap::exporting::legend {

// `text` in the legend font, its baseline starting at `origin`.
void Text(cv::Mat& image, const std::string& text, cv::Point origin, const cv::Scalar& colour);

// A 24 px line sample of `colour` / `thickness` from `at` to the right and
// its label 6 px after it (4 px lower, so the line sits at mid-height).
void LineSample(cv::Mat& image, cv::Point at, const cv::Scalar& colour, int thickness, const std::string& label,
                const cv::Scalar& text_colour);

// A 14 px filled square of `colour` (BGR) with a light grey border, its top
// left corner at (x, y), and its label right of it in near-black. Returns
// the x of the next entry on the same row (12 px after the label).
int Swatch(cv::Mat& image, int x, int y, const cv::Vec3b& colour, const std::string& label);

// `image` (CV_8UC3) on top of a white legend band of `band_rows` rows; the
// result is at least 420 px wide (white to the right of a narrower image).
// `draw` draws the legend into the result, given the band's first row.
cv::Mat WithBand(const cv::Mat& image, int band_rows, const std::function<void(cv::Mat&, int)>& draw);

}  // namespace evermap::exporting::legend
