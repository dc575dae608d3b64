// Small text utilities shared by messages and reports.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace evermap {

// The most bytes of user-supplied text (a key, a value, a line, a path
// component read from a file) that an error message echoes.
inline constexpr size_t kMaxShownBytes = 80;

// The one rule for echoing user text in messages: at most kMaxShownBytes
// bytes of `text`, made printable (Printable), followed by
// "… (N bytes)" when the text was cut, so a 10 MB key reads as
// "kkkk…kkk… (10485760 bytes)" instead of flooding the terminal.
std::string ShownText(std::string_view text);
// "" when `size` <= kMaxShownBytes, else "… (<size> bytes)": the suffix of
// ShownText, for helpers that escape the shown part their own way
// (config::QuoteValue).
std::string CutSuffix(size_t size);

// `text` with every byte outside printable ASCII written as \xNN, so data
// read from files (sensor labels, tags) is safe in messages, terminals and
// JSON. Printable text is returned unchanged.
std::string Printable(std::string_view text);

// `value` with exactly `decimals` digits after the point, like printf's
// "%.*f" (correctly rounded, any magnitude; "nan", "inf", "-inf"), for
// tables and messages. decimals in 0..17.
std::string FormatFixed(double value, int decimals);

}  // namespace evermap
