#include "evermap/core/option_table.h"

#include <numbers>

namespace evermap::config::internal {

// Must stay the formula of IniSection::GetAngleDeg (ini.cpp); a test reads
// angles through both and compares them bit for bit.
double AngleDegToRad(double deg) { return deg / 180.0 * std::numbers::pi; }

std::string RadiansFieldName(const std::string& key) {
  if (!key.ends_with("_deg")) throw std::logic_error(key + ": Angle() needs a *_deg key");
  return key.substr(0, key.size() - 4) + "_rad";
}

std::string DescribeNames(const std::vector<std::string_view>& names) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += names[i];
  }
  return out;
}

void ThrowBadDefault(const std::string& where, const std::string& message) {
  throw std::logic_error(where + ": default " + message);
}

}  // namespace evermap::config::internal
