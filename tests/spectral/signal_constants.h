// Time constants shared by the spectral test suites.
#pragma once

#include <numbers>

namespace evermap::spectral::testing {

inline constexpr double kDay = 86400.0;
inline constexpr double kWeek = 604800.0;
inline constexpr double kT0 = 1.7e9;  // an arbitrary epoch: models keep t0 explicitly
inline constexpr double kPi = std::numbers::pi;

}  // namespace evermap::spectral::testing
