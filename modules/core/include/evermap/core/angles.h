// Angle helpers shared by all modules (radians throughout).
#pragma once

#include <cmath>
#include <numbers>

namespace evermap {

// `angle` wrapped into [-pi, pi); an angle already in range comes back
// unchanged (bit for bit). Inline: the panorama camera calls it per pixel.
inline double WrapToPi(double angle) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  if (angle >= -std::numbers::pi && angle < std::numbers::pi) return angle;
  double a = std::fmod(angle + std::numbers::pi, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  // fmod can return exactly kTwoPi - ulp rounding up to kTwoPi after the add.
  a -= std::numbers::pi;
  return a >= std::numbers::pi ? a - kTwoPi : a;
}

inline constexpr double DegToRad(double deg) { return deg * std::numbers::pi / 180.0; }
inline constexpr double RadToDeg(double rad) { return rad * 180.0 / std::numbers::pi; }

}  // namespace evermap
