#include "evermap/core/text.h"

#include <algorithm>
#include <array>
#include <charconv>

namespace evermap {

std::string Printable(std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7f && c != '\\') {
      out.push_back(ch);
    } else {
      out += "\\x";
      out.push_back(kHex[c >> 4]);
      out.push_back(kHex[c & 15]);
    }
  }
  return out;
}

std::string CutSuffix(size_t size) {
  return size > kMaxShownBytes ? "\u2026 (" + std::to_string(size) + " bytes)" : std::string();
}

std::string ShownText(std::string_view text) {
  return Printable(text.substr(0, kMaxShownBytes)) + CutSuffix(text.size());
}

std::string FormatFixed(double value, int decimals) {
  // 309 integer digits at most for a finite double, a sign, a point, 17 decimals.
  std::array<char, 340> buf;
  const auto r =
      std::to_chars(buf.data(), buf.data() + buf.size(), value, std::chars_format::fixed, std::clamp(decimals, 0, 17));
  return std::string(buf.data(), r.ptr);
}

}  // namespace evermap
