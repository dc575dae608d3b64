#include "evermap/temporal/place_image.h"

#include "evermap/core/byte_io.h"

namespace evermap::temporal {

namespace {
constexpr uint64_t kMaxSide = 8192;
}

std::optional<std::string> PlaceImage::Check() const {
  if (auto e = camera.Validate()) return "place image \"" + place + "\": " + *e;
  if (channels != 1 && channels != 3) return "place image \"" + place + "\": " + std::to_string(channels) + " channels";
  const size_t expected = static_cast<size_t>(camera.width) * static_cast<size_t>(camera.height) *
                          static_cast<size_t>(channels);
  if (pixels.size() != expected) {
    return "place image \"" + place + "\": " + std::to_string(pixels.size()) + " bytes of pixels for " +
           std::to_string(expected);
  }
  return std::nullopt;
}

void WritePlaceImage(ByteWriter& w, const PlaceImage& image) {
  w.String(image.place);
  w.I64(image.stamp);
  w.VarU64(static_cast<uint64_t>(image.camera.width));
  w.VarU64(static_cast<uint64_t>(image.camera.height));
  w.F64(image.camera.fx);
  w.F64(image.camera.fy);
  w.F64(image.camera.cx);
  w.F64(image.camera.cy);
  w.VarU64(static_cast<uint64_t>(image.channels));
  w.Bytes(image.pixels);
}

PlaceImage ReadPlaceImage(ByteReader& r) {
  PlaceImage image;
  image.place = r.String(256);
  if (image.place.empty()) r.Fail("place image without a place name");
  image.stamp = r.I64();
  const size_t at = r.offset();
  const uint64_t width = r.VarU64(), height = r.VarU64();
  if (width == 0 || height == 0 || width > kMaxSide || height > kMaxSide) {
    r.FailAt(at, "place image size " + std::to_string(width) + " x " + std::to_string(height) + " out of range");
  }
  image.camera.width = static_cast<int>(width);
  image.camera.height = static_cast<int>(height);
  const size_t intrinsics_at = r.offset();
  image.camera.fx = r.F64();
  image.camera.fy = r.F64();
  image.camera.cx = r.F64();
  image.camera.cy = r.F64();
  if (auto e = image.camera.Validate()) r.FailAt(intrinsics_at, "place image intrinsics: " + *e);
  const size_t channels_at = r.offset();
  const uint64_t channels = r.VarU64();
  if (channels != 1 && channels != 3) r.FailAt(channels_at, "place image with " + std::to_string(channels) + " channels");
  image.channels = static_cast<int>(channels);
  const std::span<const uint8_t> pixels = r.Bytes(width * height * channels);
  image.pixels.assign(pixels.begin(), pixels.end());
  return image;
}

}  // namespace evermap::temporal
