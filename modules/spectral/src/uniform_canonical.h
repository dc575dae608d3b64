// Private: the canonical model state s'(i) of the uniform model (see
// uniform_model.h, "Losslessness"). Only uniform_model.cpp includes this.
//
// The kernels are out of line (noinline) so that there is exactly one
// compiled instance of the floating-point operations that decide s'(i),
// whatever the caller and however it is inlined or vectorised; the build
// uses strict ISO C++ (no FP contraction) and no -ffast-math.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <span>
#include <vector>

#include "evermap/spectral/component.h"

namespace evermap::spectral::detail {

inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

inline bool IsState(double p) { return p >= kStateThreshold; }

[[gnu::noinline]] inline double CanonicalSum(double gain, const double* amp, const double* re, size_t k) {
  double p = gain;
  for (size_t c = 0; c < k; ++c) p += amp[c] * re[c];
  return p;
}

// Runs the recurrence over `len` >= 1 samples starting at sample `first`
// (the phasors' sample): per sample, s' = (gain + Σ a·Re z >= 0.5), then
// z *= e^{iω}. Appends to `out` (if given) each sample whose s' differs from
// the previous one (`previous` = s' before `first`); returns the last s'.
// Fit, load and Add() all use this one compiled loop.
[[gnu::noinline]] inline bool CanonicalRun(double gain, const double* amp, const double* cw,
                                           const double* sw, double* re, double* im, size_t k,
                                           int64_t first, int64_t len, bool previous,
                                           std::vector<int64_t>* out) {
  for (int64_t j = 0; j < len; ++j) {
    double p = gain;
    for (size_t c = 0; c < k; ++c) p += amp[c] * re[c];
    const bool v = p >= kStateThreshold;
    if (v != previous && out != nullptr) out->push_back(first + j);
    previous = v;
    for (size_t c = 0; c < k; ++c) {
      const double r = re[c] * cw[c] - im[c] * sw[c];
      const double i = re[c] * sw[c] + im[c] * cw[c];
      re[c] = r;
      im[c] = i;
    }
  }
  return previous;
}

// Phasors exp(i(2π·frac(j0·dt/T) − φ)) at block start j0.
[[gnu::noinline]] inline void CanonicalAnchor(std::span<const Component> comps, double dt, int64_t j0,
                                       double* re, double* im) {
  for (size_t c = 0; c < comps.size(); ++c) {
    double u = static_cast<double>(j0) * dt / comps[c].period_s;
    u -= std::floor(u);
    const double theta = kTwoPi * u - comps[c].phase_rad;
    re[c] = std::cos(theta);
    im[c] = std::sin(theta);
  }
}

// Transitions of s' over [0, n) (s'(−1) = 0), block by block. A block whose
// start value is farther from 0.5 than the components can move within it
// (plus a margin far above the recurrence's rounding error) provably has the
// start's state at every sample, so it is not stepped through.
inline std::vector<int64_t> CanonicalTransitions(double gain, std::span<const Component> comps,
                                          std::span<const double> amp, std::span<const double> cw,
                                          std::span<const double> sw, std::span<const double> slope,
                                          double dt, int block_log2, int64_t n) {
  const size_t k = comps.size();
  const int64_t block = int64_t{1} << block_log2;
  std::vector<double> re(k), im(k);
  double amp_sum = 0.0;
  for (double a : amp) amp_sum += a;
  // Far above the rounding error of <= 2^16 rotations (~1e-11 · Σa).
  const double margin = 1e-9 * (1.0 + amp_sum);
  std::vector<int64_t> out;
  bool previous = false;
  for (int64_t j0 = 0; j0 < n; j0 += block) {
    const int64_t len = std::min(block, n - j0);
    CanonicalAnchor(comps, dt, j0, re.data(), im.data());
    const double p0 = CanonicalSum(gain, amp.data(), re.data(), k);
    double reach = margin;
    for (size_t c = 0; c < k; ++c) {
      reach += std::min(2.0 * amp[c], slope[c] * static_cast<double>(len - 1));
    }
    if (p0 - kStateThreshold > reach || kStateThreshold - p0 > reach) {
      const bool v = p0 > kStateThreshold;  // the whole block, provably
      if (v != previous) out.push_back(j0);
      previous = v;
      continue;
    }
    previous = CanonicalRun(gain, amp.data(), cw.data(), sw.data(), re.data(), im.data(), k, j0, len,
                            previous, &out);
  }
  return out;
}

}  // namespace evermap::spectral::detail
