// Images as files: OpenCV encoding (by file extension) and an atomic write
// (core/atomic_file.h), so a failed export never leaves a partial file. Used
// by every PNG export and by the CLI for rendered images. OpenCV stays out of
// this header (cv::Mat is only declared).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cv {
class Mat;
}

namespace evermap::exporting {

// `image` (8-bit BGR / grey, or 16-bit grey for PNG) encoded in the format of
// `extension` (".png", ".jpg", ".jpeg", ".bmp", ...). IoError naming `what`
// (a file name or a description) if OpenCV cannot encode it.
std::vector<uint8_t> EncodeImage(const cv::Mat& image, const std::string& extension, const std::string& what);

// EncodeImage then an atomic write to `path`.
void WriteImage(const std::string& path, const cv::Mat& image, const std::string& extension);
// WriteImage as PNG, whatever the extension of `path`.
void WritePng(const std::string& path, const cv::Mat& image);

}  // namespace evermap::exporting
