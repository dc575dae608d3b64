// The one grammar of spectral order lists on the command line
// (`spectral eval --orders`, `temporal localise --order`): a range "0..4" or
// "0-4", one order "2", or a list "0,2,4".
#pragma once

#include <string>
#include <vector>

namespace evermap::app {

// Every order must be an integer in 0..max_order; `why_max` (may be empty)
// says where the bound comes from, e.g. "the map's max_order". UsageError
// naming `option` and the text otherwise, or for an empty range (4..2).
std::vector<int> ParseOrders(const std::string& option, const std::string& text, int max_order,
                             const std::string& why_max = "");

}  // namespace evermap::app
