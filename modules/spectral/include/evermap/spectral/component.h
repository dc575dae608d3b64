// The periodic components shared by every FreMEn model kind.
//
// FreMEn (Krajník et al., "Spectral analysis for long-term robotic mapping",
// ICRA 2014, §III) models a binary state s(t) by its most prominent Fourier
// components. evermap stores each component with its period in seconds (not
// an FFT bin, which would silently change meaning as samples are added):
//
//   p(t) = gain + Σ_k amplitude_k · cos(2π·(t − t0)/period_k − phase_k)
//
// estimate(t) = clamp(p(t), 0, 1) and state(t) = estimate(t) >= 0.5: ONE
// threshold convention everywhere (the reference code mixes >= and >).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>

namespace evermap::spectral {

struct Component {
  double period_s = 0.0;
  double amplitude = 0.0;  // >= 0
  double phase_rad = 0.0;  // in (-π, π]
};

inline constexpr double kStateThreshold = 0.5;

// p clamped to [0, 1]; a NaN (a time so far from t0 that the phases are
// meaningless, e.g. 1e308 s) gives 0, so an estimate is never NaN.
inline double Clamp01(double p) { return p >= 0.0 ? (p <= 1.0 ? p : 1.0) : 0.0; }
inline bool StateOf(double estimate) { return estimate >= kStateThreshold; }

// p(t) before clamping; `dt_s` is t − t0 in seconds.
inline double EvaluateRaw(double gain, std::span<const Component> components, double dt_s) {
  double p = gain;
  for (const Component& c : components) {
    p += c.amplitude * std::cos(2.0 * std::numbers::pi * dt_s / c.period_s - c.phase_rad);
  }
  return p;
}

}  // namespace evermap::spectral
