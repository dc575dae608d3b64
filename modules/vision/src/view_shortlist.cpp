#include "evermap/vision/view_shortlist.h"

#include <algorithm>
#include <numeric>

#include "evermap/core/ini.h"
#include "evermap/core/option_table.h"
#include "evermap/core/options.h"

namespace evermap::vision {

using config::Range;

namespace {
const config::OptionTable<ShortlistOptions>& ShortlistTable() {
  static const config::OptionTable<ShortlistOptions> table = {
      config::Integer("probe_features", &ShortlistOptions::probe_features, Range::Closed(1, 100000)),
      config::Integer("shortlist_size", &ShortlistOptions::shortlist_size, Range::Closed(1, 100000)),
  };
  return table;
}
}  // namespace

ShortlistOptions ShortlistOptions::FromConfig(const config::IniSection& s) {
  return config::ReadOptions(s, ShortlistTable());
}

std::optional<std::string> ShortlistOptions::Validate() const {
  return config::ValidateOptions(*this, ShortlistTable()).Error();
}

namespace {

// Rows of `query` evenly spaced, at most `count` of them (all if fewer).
DescriptorMatrix Probe(const DescriptorMatrix& query, size_t count) {
  if (query.rows() <= count) return query;
  DescriptorMatrix probe(query.kind(), query.dims());
  probe.Reserve(count);
  for (size_t k = 0; k < count; ++k) {
    const size_t row = k * query.rows() / count;
    if (query.is_binary()) {
      probe.AppendBinary(query.BinaryRow(row));
    } else {
      probe.AppendFloat(query.FloatRow(row));
    }
  }
  return probe;
}

}  // namespace

ShortlistResult MatchAgainstViewsShortlisted(const DescriptorMatrix& query,
                                             std::span<const DescriptorMatrix* const> views,
                                             const MatchOptions& match, const ShortlistOptions& shortlist) {
  config::ThrowIfInvalid(shortlist, "shortlist options");
  ShortlistResult out;
  out.views.resize(views.size());
  for (size_t v = 0; v < views.size(); ++v) out.views[v].view_index = v;
  out.probe_scores.assign(views.size(), 0);

  const auto keep = static_cast<size_t>(shortlist.shortlist_size);
  if (views.size() <= keep) {
    // Everything fits: the exact, one-pass result.
    std::vector<ViewMatches> all = MatchAgainstViews(query, views, match);
    out.shortlist.resize(views.size());
    std::iota(out.shortlist.begin(), out.shortlist.end(), size_t{0});
    for (size_t v = 0; v < views.size(); ++v) out.probe_scores[v] = static_cast<uint32_t>(all[v].matches.size());
    std::stable_sort(out.shortlist.begin(), out.shortlist.end(),
                     [&](size_t a, size_t b) { return out.probe_scores[a] > out.probe_scores[b]; });
    out.views = std::move(all);
    return out;
  }

  const DescriptorMatrix probe = Probe(query, static_cast<size_t>(shortlist.probe_features));
  const std::vector<ViewMatches> scored = MatchAgainstViews(probe, views, match);
  for (size_t v = 0; v < views.size(); ++v) out.probe_scores[v] = static_cast<uint32_t>(scored[v].matches.size());

  std::vector<size_t> order(views.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(keep), order.end(),
                    [&](size_t a, size_t b) {
                      return out.probe_scores[a] != out.probe_scores[b] ? out.probe_scores[a] > out.probe_scores[b]
                                                                        : a < b;
                    });
  out.shortlist.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(keep));
  for (size_t v : out.shortlist) out.views[v].matches = MatchDescriptors(query, *views[v], match);
  return out;
}

}  // namespace evermap::vision
