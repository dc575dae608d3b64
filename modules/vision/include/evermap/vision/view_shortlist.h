// One query against many stored views in two passes, so the cost grows
// with (probe rows x views) + (shortlist x full match) instead of
// (all rows x views):
//   1. a probe of `probe_features` query rows, evenly spaced over the query,
//      is matched (same MatchOptions) against every view; the probe match
//      count scores the view;
//   2. the `shortlist_size` best-scoring views (ties: lower index first) are
//      matched in full, exactly as MatchDescriptors would.
// Views outside the shortlist get no matches. With no more views than the
// shortlist, every view is matched in full and the result equals
// MatchAgainstViews.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "evermap/vision/matching.h"

namespace evermap::config {
class IniSection;
}

namespace evermap::vision {

struct ShortlistOptions {
  int probe_features = 128;  // query rows that score every view
  int shortlist_size = 32;   // views matched in full

  // Keys: probe_features, shortlist_size; both optional.
  static ShortlistOptions FromConfig(const config::IniSection& section);
  std::optional<std::string> Validate() const;
};

struct ShortlistResult {
  std::vector<ViewMatches> views;   // one per input view, same order; empty unless shortlisted
  std::vector<size_t> shortlist;    // indices of the views matched in full, best probe score first
  std::vector<uint32_t> probe_scores;  // per input view: probe matches
};

// DataError as MatchAgainstViews for incompatible views.
ShortlistResult MatchAgainstViewsShortlisted(const DescriptorMatrix& query,
                                             std::span<const DescriptorMatrix* const> views,
                                             const MatchOptions& match, const ShortlistOptions& shortlist);

}  // namespace evermap::vision
