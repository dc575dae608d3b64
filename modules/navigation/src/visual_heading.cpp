#include "evermap/navigation/visual_heading.h"

#include <cmath>
#include <stdexcept>

#include "evermap/core/angles.h"
#include "evermap/core/option_table.h"
#include "evermap/core/options.h"

namespace evermap::navigation {
namespace {

// A usable vote: an estimate with a positive similarity.
bool Votes(const std::optional<NodeHeading>& h) {
  if (!h) return false;
  if (!std::isfinite(h->theta_rad) || !std::isfinite(h->similarity) || h->similarity < 0.0) {
    throw std::invalid_argument("CombineHeadings: angles must be finite and similarities finite and >= 0");
  }
  return h->similarity > 0.0;
}

const config::OptionTable<HeadingOptions>& Table() {
  static const config::OptionTable<HeadingOptions> table = {
      config::Number("max_hold_s", &HeadingOptions::max_hold_s, config::Range::Closed(0.0, 60.0)),
  };
  return table;
}

}  // namespace

std::optional<HeadingEstimate> CombineHeadings(const std::optional<NodeHeading>& current,
                                               const std::optional<NodeHeading>& next) {
  const bool k = Votes(current), j = Votes(next);
  if (!k && !j) return std::nullopt;
  const double sk = k ? current->similarity : 0.0;
  const double sj = j ? next->similarity : 0.0;
  HeadingEstimate out;
  out.weight_current = sk / (sk + sj);
  out.weight_next = sj / (sk + sj);
  const double s = (k ? out.weight_current * std::sin(current->theta_rad) : 0.0) +
                   (j ? out.weight_next * std::sin(next->theta_rad) : 0.0);
  const double c = (k ? out.weight_current * std::cos(current->theta_rad) : 0.0) +
                   (j ? out.weight_next * std::cos(next->theta_rad) : 0.0);
  // Two opposite votes of equal weight cancel: the direction of the larger
  // single vote is as good an answer as any, and deterministic.
  out.theta_rad = (std::abs(s) < 1e-12 && std::abs(c) < 1e-12)
                      ? WrapToPi(sk >= sj ? current->theta_rad : next->theta_rad)
                      : WrapToPi(std::atan2(s, c));
  return out;
}

HeadingOptions HeadingOptions::FromConfig(const config::IniSection& section) {
  return config::ReadOptions(section, Table());
}

std::optional<std::string> HeadingOptions::Validate() const { return config::ValidateOptions(*this, Table()).Error(); }

const char* HeadingStatusName(HeadingStatus status) {
  switch (status) {
    case HeadingStatus::kBoth: return "both";
    case HeadingStatus::kOneNode: return "one_node";
    case HeadingStatus::kHolding: return "holding";
    case HeadingStatus::kStop: break;
  }
  return "stop";
}

HeadingFilter::HeadingFilter(HeadingOptions options) : options_(options) {
  config::ThrowIfInvalid(options_, "heading options");
}

HeadingDecision HeadingFilter::Update(double t_s, const std::optional<NodeHeading>& current,
                                      const std::optional<NodeHeading>& next) {
  HeadingDecision d;
  if (const auto e = CombineHeadings(current, next)) {
    last_ = e;
    last_t_s_ = t_s;
    d.status = e->weight_current > 0.0 && e->weight_next > 0.0 ? HeadingStatus::kBoth : HeadingStatus::kOneNode;
    d.theta_rad = e->theta_rad;
    d.weight_current = e->weight_current;
    d.weight_next = e->weight_next;
    return d;
  }
  if (last_ && t_s - last_t_s_ <= options_.max_hold_s) {
    d.status = HeadingStatus::kHolding;
    d.theta_rad = last_->theta_rad;
    return d;
  }
  d.status = HeadingStatus::kStop;
  return d;
}

}  // namespace evermap::navigation
