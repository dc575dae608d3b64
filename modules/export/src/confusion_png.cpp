#include "evermap/export/confusion_png.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <stdexcept>

#include "evermap/core/atomic_file.h"
#include "evermap/core/text.h"
#include "evermap/export/image_file.h"
#include "legend.h"

namespace evermap::exporting {

namespace {
constexpr int kCell = 30;
constexpr int kLabelWidth = 104;  // row labels, left of the first panel
constexpr int kTop = 46;         // title and column labels
constexpr int kBottom = 26;      // error rate
constexpr int kGap = 24;
}  // namespace

std::vector<uint8_t> RenderConfusionPng(const std::vector<std::string>& labels,
                                        const std::vector<ConfusionPanel>& panels) {
  if (panels.empty()) throw std::invalid_argument("RenderConfusionPng: no panel");
  if (labels.empty()) throw std::invalid_argument("RenderConfusionPng: no label");
  const size_t n = labels.size();
  for (size_t p = 0; p < panels.size(); ++p) {
    bool ok = panels[p].counts.size() == n;
    for (const auto& row : panels[p].counts) ok = ok && row.size() == n + 1;
    if (!ok) throw std::invalid_argument("RenderConfusionPng: panel " + std::to_string(p) + " is not " +
                                         std::to_string(n) + " x " + std::to_string(n + 1));
  }
  const int grid_w = static_cast<int>(n + 1) * kCell, grid_h = static_cast<int>(n) * kCell;
  const int width = kLabelWidth + static_cast<int>(panels.size()) * (grid_w + kGap);
  const int height = kTop + grid_h + kBottom;
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Scalar ink(20, 20, 20);
  for (size_t r = 0; r < n; ++r) {
    legend::Text(image, std::to_string(r + 1) + " " + labels[r], cv::Point(4, kTop + static_cast<int>(r) * kCell + 19), ink);
  }
  for (size_t p = 0; p < panels.size(); ++p) {
    const int x0 = kLabelWidth + static_cast<int>(p) * (grid_w + kGap);
    legend::Text(image, panels[p].title, cv::Point(x0, 16), ink);
    for (size_t c = 0; c <= n; ++c) {
      const std::string head = c == n ? "none" : std::to_string(c + 1);
      legend::Text(image, head, cv::Point(x0 + static_cast<int>(c) * kCell + (c == n ? 1 : 11), kTop - 6), ink);
    }
    uint64_t total = 0, wrong = 0;
    for (size_t r = 0; r < n; ++r) {
      uint64_t row_total = 0;
      for (const uint32_t v : panels[p].counts[r]) row_total += v;
      total += row_total;
      for (size_t c = 0; c <= n; ++c) {
        const uint32_t v = panels[p].counts[r][c];
        if (c != r) wrong += v;
        const double s = row_total > 0 ? static_cast<double>(v) / static_cast<double>(row_total) : 0.0;
        // white -> dark blue (diagonal) or dark red (mistakes), BGR
        const cv::Scalar fill = c == r ? cv::Scalar(255 - 115 * s, 255 - 205 * s, 255 - 225 * s)
                                       : cv::Scalar(255 - 225 * s, 255 - 225 * s, 255 - 75 * s);
        const cv::Rect cell(x0 + static_cast<int>(c) * kCell, kTop + static_cast<int>(r) * kCell, kCell, kCell);
        cv::rectangle(image, cell, fill, cv::FILLED);
        cv::rectangle(image, cell, cv::Scalar(200, 200, 200), 1);
        if (v > 0) {
          const cv::Scalar text = s > 0.5 ? cv::Scalar(255, 255, 255) : ink;
          legend::Text(image, std::to_string(v), cv::Point(cell.x + 3, cell.y + 19), text);
        }
      }
    }
    const double rate = total > 0 ? 100.0 * static_cast<double>(wrong) / static_cast<double>(total) : 0.0;
    legend::Text(image, "error " + FormatFixed(rate, 1) + " % (" + std::to_string(wrong) + "/" + std::to_string(total) +
                            ")",
                 cv::Point(x0, kTop + grid_h + 18), ink);
  }
  return EncodeImage(image, ".png", "confusion matrix");
}

void WriteConfusionPng(const std::string& path, const std::vector<std::string>& labels,
                       const std::vector<ConfusionPanel>& panels) {
  WriteFileAtomically(path, RenderConfusionPng(labels, panels));
}

}  // namespace evermap::exporting
