// EquirectCamera::FromConfig (kept apart so the camera itself needs no INI code).
#include <string>

#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "evermap/vision/equirect_camera.h"

namespace evermap::vision {

using config::Range;

EquirectCamera EquirectCamera::FromConfig(const config::IniSection& s) {
  const int width = static_cast<int>(s.GetInt("width", Range::Closed(8, 65536)));
  const int height = static_cast<int>(s.GetInt("height", Range::Closed(4, 65536)));
  const bool has_min = s.Has("elevation_min_deg");
  const bool has_max = s.Has("elevation_max_deg");
  if (has_min != has_max) {
    config::ThrowInvalidOptions(s, "elevation_min_deg and elevation_max_deg must be given together");
  }
  if (!has_min) {
    if (height > width / 2) {
      config::ThrowInvalidOptions(
          s, "height = " + std::to_string(height) + ": without elevation_min_deg/_max_deg the "
             "pixels are square, which needs height <= width / 2 = " + std::to_string(width / 2));
    }
    return SquarePixels(width, height);
  }
  const double lo = s.GetAngleDeg("elevation_min_deg", Range::Closed(-90, 90));
  const double hi = s.GetAngleDeg("elevation_max_deg", Range::Closed(-90, 90));
  if (!(lo < hi)) {
    config::ThrowInvalidOptions(s, "elevation_min_deg must be < elevation_max_deg");
  }
  return EquirectCamera(width, height, lo, hi);
}

}  // namespace evermap::vision
