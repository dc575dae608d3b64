// Small text utilities shared by messages and reports.
#pragma once

#include <string>
#include <string_view>

namespace evermap {

// `text` with every byte outside printable ASCII written as \xNN, so data
// read from files (sensor labels, tags) is safe in messages, terminals and
// JSON. Printable text is returned unchanged.
std::string Printable(std::string_view text);

}  // namespace evermap
