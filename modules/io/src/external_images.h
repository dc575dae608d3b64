// Turning an observation's images into external image files, as
// rawlog_writer.h describes (names, formats, what stays embedded). Private
// to io.
#pragma once

#include <cstdint>
#include <memory>
#include <set>
#include <string>

#include "evermap/io/rawlog_writer.h"

namespace mrpt::img {
class CImage;
}

namespace evermap::io::internal {

class ImageExternaliser {
 public:
  // Files go into `folder` (existing); `jpeg_quality` for JPEG files.
  ImageExternaliser(std::string folder, ExternalImageFormat format, int jpeg_quality);

  // A shallow copy of `object` whose images are external, each written to
  // the folder first; nullptr if `object` has no embedded image to move
  // (write it as it is). IoError naming the image file on a write failure.
  std::shared_ptr<mrpt::serialization::CSerializable> Externalise(const mrpt::serialization::CSerializable& object);

  uint64_t files() const { return files_; }
  uint64_t bytes() const { return bytes_; }

 private:
  // Writes `image` as <stem>.<ext> (made unique) and points `target` at it.
  void Move(const mrpt::img::CImage& image, const std::string& stem, mrpt::img::CImage& target);

  std::string folder_;
  ExternalImageFormat format_;
  int jpeg_quality_;
  std::set<std::string> names_;
  uint64_t files_ = 0;
  uint64_t bytes_ = 0;
};

}  // namespace evermap::io::internal
