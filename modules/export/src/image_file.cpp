#include "evermap/export/image_file.h"

#include <opencv2/core/mat.hpp>
#include <opencv2/imgcodecs.hpp>

#include "evermap/core/atomic_file.h"
#include "evermap/core/error.h"

namespace evermap::exporting {

std::vector<uint8_t> EncodeImage(const cv::Mat& image, const std::string& extension, const std::string& what) {
  std::vector<uint8_t> bytes;
  if (!cv::imencode(extension, image, bytes)) throw IoError(what + ": could not encode the image as " + extension);
  return bytes;
}

void WriteImage(const std::string& path, const cv::Mat& image, const std::string& extension) {
  WriteFileAtomically(path, EncodeImage(image, extension, path));
}

void WritePng(const std::string& path, const cv::Mat& image) { WriteImage(path, image, ".png"); }

}  // namespace evermap::exporting
