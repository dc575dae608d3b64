// A non-owning view of 8-bit image memory, so that public vision headers
// need no OpenCV or MRPT types.
#pragma once

#include <cstddef>
#include <cstdint>

namespace evermap::vision {

struct ImageView {
  const uint8_t* data = nullptr;
  int width = 0;
  int height = 0;
  int channels = 1;         // 1 (grey) or 3 (BGR, OpenCV/MRPT order)
  size_t stride_bytes = 0;  // bytes from one row to the next (>= width * channels)

  static ImageView Gray(const uint8_t* data, int width, int height, size_t stride_bytes = 0) {
    return {data, width, height, 1, stride_bytes ? stride_bytes : static_cast<size_t>(width)};
  }
};

}  // namespace evermap::vision
