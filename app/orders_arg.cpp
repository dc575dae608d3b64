#include "orders_arg.h"

#include "evermap/core/error.h"
#include "evermap/core/options.h"

namespace evermap::app {

std::vector<int> ParseOrders(const std::string& option, const std::string& text, int max_order,
                             const std::string& why_max) {
  const std::string where = option + " " + config::QuoteValue(text);
  auto number = [&](const std::string& s) {
    int64_t v = 0;
    if (config::ParseInt(s, v) || v < 0 || v > max_order) {
      throw UsageError(where + ": expected orders in 0.." + std::to_string(max_order) +
                       (why_max.empty() ? "" : " (" + why_max + ")") +
                       " as a range (0..4 or 0-4), one order (2) or a list (0,2,4)");
    }
    return static_cast<int>(v);
  };
  std::vector<int> out;
  size_t sep = text.find("..");
  size_t sep_len = 2;
  if (sep == std::string::npos) {
    sep = text.find('-');
    sep_len = 1;
  }
  if (sep != std::string::npos) {
    const int lo = number(text.substr(0, sep));
    const int hi = number(text.substr(sep + sep_len));
    if (lo > hi) throw UsageError(where + ": empty range");
    for (int k = lo; k <= hi; ++k) out.push_back(k);
    return out;
  }
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    out.push_back(number(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

}  // namespace evermap::app
