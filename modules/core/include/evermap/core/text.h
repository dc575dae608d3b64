// Small text utilities shared by messages and reports.
#pragma once

#include <string>
#include <string_view>

namespace evermap {

// `text` with every byte outside printable ASCII written as \xNN, so data
// read from files (sensor labels, tags) is safe in messages, terminals and
// JSON. Printable text is returned unchanged.
std::string Printable(std::string_view text);

// `value` with exactly `decimals` digits after the point, like printf's
// "%.*f" (correctly rounded, any magnitude; "nan", "inf", "-inf"), for
// tables and messages. decimals in 0..17.
std::string FormatFixed(double value, int decimals);

}  // namespace evermap
