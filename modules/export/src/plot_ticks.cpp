// Nice tick values and their labels (plot.h, plot_internal.h).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "evermap/export/plot.h"
#include "plot_internal.h"

namespace evermap::exporting {
namespace {

// Tick positions are k * step; a tolerance of 1e-9 steps keeps 1 / 0.2 = 5.
constexpr double kTolerance = 1e-9;

// A nice step m x 10^e (m in {1, 2, 5}).
struct NiceStep {
  int mantissa = 1;
  int exponent = 0;
  double Value() const { return Multiple(1); }
  // k * step, rounded once: 3 x 0.2 is 6 / 10 = 0.6, not 3 * 0.2.
  double Multiple(int64_t k) const {
    const double km = static_cast<double>(k) * mantissa;
    return exponent < 0 ? km / std::pow(10.0, -exponent) : km * std::pow(10.0, exponent);
  }
  NiceStep Next() const {
    if (mantissa == 1) return {2, exponent};
    if (mantissa == 2) return {5, exponent};
    return {1, exponent + 1};
  }
};

void CheckRange(double lo, double hi, int max_ticks, int min_max_ticks, const char* what) {
  char range[80];
  std::snprintf(range, sizeof range, "[%g, %g]", lo, hi);
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi) || !std::isfinite(hi - lo)) {
    throw std::invalid_argument(std::string(what) + ": the range " + range + " must be finite with lo < hi");
  }
  if (std::max(std::abs(lo), std::abs(hi)) / (hi - lo) > 1e12) {
    throw std::invalid_argument(std::string(what) + ": the range " + range +
                                " is too narrow for its magnitude (span < 1e-12 of it)");
  }
  if (max_ticks < min_max_ticks) {
    throw std::invalid_argument(std::string(what) + ": max_ticks = " + std::to_string(max_ticks) +
                                " must be >= " + std::to_string(min_max_ticks));
  }
}

// The ticks [first, last] (as multiples of the step) of the smallest nice
// step for which last - first + 1 <= max_ticks, `bounds` giving them.
std::vector<double> Ticks(double lo, double hi, int max_ticks,
                          const std::function<std::pair<int64_t, int64_t>(double)>& bounds) {
  // A step of span / 100 or less has far more than 8 ticks: start there.
  NiceStep step{1, static_cast<int>(std::floor(std::log10(hi - lo))) - 2};
  for (int i = 0; i < 64; ++i, step = step.Next()) {
    const auto [first, last] = bounds(step.Value());
    if (last - first + 1 > max_ticks) continue;
    std::vector<double> ticks;
    for (int64_t k = first; k <= last; ++k) ticks.push_back(step.Multiple(k));
    return ticks;
  }
  return {};  // unreachable: ~20 decades up every range has <= 3 ticks
}

}  // namespace

std::vector<double> NiceTicks(double lo, double hi, int max_ticks) {
  CheckRange(lo, hi, max_ticks, 3, "NiceTicks");
  return Ticks(lo, hi, max_ticks, [&](double step) {
    return std::pair{static_cast<int64_t>(std::floor(lo / step + kTolerance)),
                     static_cast<int64_t>(std::ceil(hi / step - kTolerance))};
  });
}

namespace plot {

std::vector<double> TicksWithin(double lo, double hi, int max_ticks) {
  CheckRange(lo, hi, max_ticks, 1, "plot ticks");
  return Ticks(lo, hi, max_ticks, [&](double step) {
    return std::pair{static_cast<int64_t>(std::ceil(lo / step - kTolerance)),
                     static_cast<int64_t>(std::floor(hi / step + kTolerance))};
  });
}

std::string TickLabel(double value, const std::vector<double>& ticks) {
  const double step = ticks.size() >= 2 ? ticks[1] - ticks[0] : std::max(std::abs(value), 1.0);
  if (std::abs(value) < step * 1e-6) value = 0.0;  // no "-0"
  double largest = 0.0;
  for (double t : ticks) largest = std::max(largest, std::abs(t));
  char text[64];
  if (largest >= 1e7 || step < 1e-5) {
    std::snprintf(text, sizeof text, "%.4g", value);
  } else {
    const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + kTolerance)));
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
  }
  return text;
}

}  // namespace plot
}  // namespace evermap::exporting
