#include "evermap/temporal/place_score.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace evermap::temporal {

uint32_t HammingMismatches(std::span<const float> p, std::span<const uint8_t> occupied, double threshold) {
  assert(p.size() == occupied.size());
  uint32_t mismatches = 0;
  for (size_t k = 0; k < p.size(); ++k) {
    if ((p[k] >= threshold) != (occupied[k] != 0)) ++mismatches;
  }
  return mismatches;
}

double LogLikelihoodRatio(std::span<const float> p, std::span<const uint8_t> occupied, double floor) {
  assert(p.size() == occupied.size());
  assert(floor > 0.0 && floor < 0.5);
  const double log_half = std::log(0.5);
  double sum = 0.0;
  for (size_t k = 0; k < p.size(); ++k) {
    const double q = std::clamp(static_cast<double>(p[k]), floor, 1.0 - floor);
    sum += std::log(occupied[k] != 0 ? q : 1.0 - q) - log_half;
  }
  return sum;
}

}  // namespace evermap::temporal
