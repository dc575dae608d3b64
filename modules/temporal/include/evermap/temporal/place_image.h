// The last image of a place, kept with its spectral feature set so that the
// predicted features can be drawn on what the place looked like
// (`evermap places predict --png`). An 8-bit image owned by value (rows
// packed, no padding; 1 channel grey or 3 channels BGR, OpenCV/MRPT order),
// the pinhole intrinsics it was taken with and its time.
//
// Encoding (byte_io; chunk "IMAG" of a `.evpl` file, feature_place_file.h):
//   String place, I64 stamp (ticks), VarU64 width, VarU64 height,
//   f64 fx, fy, cx, cy, VarU64 channels (1 or 3),
//   width × height × channels bytes of pixels.
// ReadPlaceImage validates every field (sizes 1..8192, intrinsics valid,
// the pixel count exact) and fails the reader at the offending offset.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "evermap/core/time.h"
#include "evermap/vision/image_view.h"
#include "evermap/vision/pinhole_camera.h"

namespace evermap {
class ByteReader;
class ByteWriter;
}  // namespace evermap

namespace evermap::temporal {

struct PlaceImage {
  std::string place;
  Ticks stamp = 0;
  vision::PinholeIntrinsics camera;  // camera.width x camera.height is the image size
  int channels = 3;
  std::vector<uint8_t> pixels;       // camera.height rows of camera.width * channels bytes

  vision::ImageView view() const {
    return {pixels.data(), camera.width, camera.height, channels,
            static_cast<size_t>(camera.width) * static_cast<size_t>(channels)};
  }
  // Message naming the first broken rule (valid intrinsics, 1 or 3
  // channels, exact pixel count), or nullopt.
  std::optional<std::string> Check() const;
};

void WritePlaceImage(ByteWriter& out, const PlaceImage& image);
PlaceImage ReadPlaceImage(ByteReader& in);

}  // namespace evermap::temporal
