#include "evermap/spectral/uniform_model.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "evermap/core/ini.h"
#include "evermap/core/option_table.h"
#include "evermap/core/options.h"
#include "fft_plan_cache.h"
#include "uniform_canonical.h"

namespace evermap::spectral {
namespace {

constexpr uint8_t kUnknownValue = static_cast<uint8_t>(SampleState::kUnknown);

// A run-length view helper: calls f(begin, end, value) for each run.
template <class F>
void ForEachRun(std::span<const int64_t> starts, std::span<const uint8_t> values, int64_t n, F&& f) {
  for (size_t r = 0; r < starts.size(); ++r) {
    f(starts[r], r + 1 < starts.size() ? starts[r + 1] : n, values[r]);
  }
}

}  // namespace

// ---------------------------------------------------------------- options

namespace {
const config::OptionTable<UniformOptions>& UniformTable() {
  using O = UniformOptions;
  using config::Range;
  static const config::OptionTable<O> table = {
      config::Integer("order", &O::order, Range::Closed(0, O::kMaxOrder)),
      config::Number("min_period_s", &O::min_period_s, Range::NonNegative()),
      config::Number("max_period_s", &O::max_period_s, Range::NonNegative()),
      config::Integer("first_bin", &O::first_bin, Range::Closed(0, 1e15)),
      config::Integer("last_bin", &O::last_bin, Range::Closed(0, 1e15)),
  };
  return table;
}
}  // namespace

UniformOptions UniformOptions::FromConfig(const config::IniSection& s) {
  return config::ReadOptions(s, UniformTable());
}

std::optional<std::string> UniformOptions::Validate() const {
  return config::ValidateOptions(*this, UniformTable())
      .Check(min_period_s == 0 || max_period_s == 0 || min_period_s <= max_period_s,
             "min_period_s", min_period_s, "must be <= max_period_s")
      .Check(first_bin == 0 || last_bin == 0 || first_bin <= last_bin, "first_bin", first_bin,
             "must be <= last_bin")
      .Error();
}

// ---------------------------------------------------------------- construction

UniformModel::UniformModel(double t0_s, double dt_s, UniformOptions options)
    : t0_s_(t0_s), dt_s_(dt_s), options_(options) {
  if (!std::isfinite(t0_s)) throw std::invalid_argument("UniformModel: t0 must be finite");
  if (!std::isfinite(dt_s) || !(dt_s > 0)) throw std::invalid_argument("UniformModel: dt must be finite and > 0");
  if (auto error = options_.Validate()) throw std::invalid_argument("UniformModel: " + *error);
}

UniformModel UniformModel::Fit(double t0_s, double dt_s, std::span<const SampleState> samples,
                               UniformOptions options) {
  UniformModel m(t0_s, dt_s, options);
  if (samples.size() > static_cast<uint64_t>(kMaxSamples)) throw std::length_error("UniformModel: too many samples");
  const int64_t n = static_cast<int64_t>(samples.size());
  bool in_gap = false;
  const auto* bytes = reinterpret_cast<const uint8_t*>(samples.data());
  static_assert(sizeof(SampleState) == 1);
  for (int64_t i = 0; i < n;) {
    const uint8_t v = bytes[i];
    if (v > kUnknownValue) throw std::invalid_argument("UniformModel: invalid SampleState value");
    m.AppendRun(i, v);
    if ((v == kUnknownValue) != in_gap) {
      m.gaps_.AppendBoundary(i);
      in_gap = !in_gap;
    }
    if (v != kUnknownValue) m.last_known_ = v != 0;
    // Skip the run, eight bytes at a time.
    const uint64_t pattern = 0x0101010101010101ull * v;
    ++i;
    while (i + 8 <= n) {
      uint64_t word;
      std::memcpy(&word, bytes + i, 8);
      if (word != pattern) break;
      i += 8;
    }
    while (i < n && bytes[i] == v) ++i;
  }
  m.sample_count_ = n;
  m.Refit();
  return m;
}

void UniformModel::AppendRun(int64_t start, uint8_t value) {
  if (!run_value_.empty() && run_value_.back() == value) return;
  run_start_.push_back(start);
  run_value_.push_back(value);
}

// ---------------------------------------------------------------- canonical s'(i)

void UniformModel::RebuildCanonical() {
  const size_t k = components_.size();
  amp_.resize(k);
  cos_w_.resize(k);
  sin_w_.resize(k);
  slope_.resize(k);
  for (size_t c = 0; c < k; ++c) {
    const double w = detail::kTwoPi * dt_s_ / components_[c].period_s;
    amp_[c] = components_[c].amplitude;
    cos_w_[c] = std::cos(w);
    sin_w_[c] = std::sin(w);
    slope_[c] = amp_[c] * std::abs(w);
  }
  phasor_re_.assign(k, 0.0);
  phasor_im_.assign(k, 0.0);
  phasor_index_ = -1;
}

bool UniformModel::ModelStateAt(int64_t i) const {
  if (i < 0) throw std::out_of_range("UniformModel::ModelStateAt: negative sample");
  const size_t k = components_.size();
  const int64_t block_start = i & ~((int64_t{1} << block_log2_) - 1);
  // Reuse the running phasors only if they were anchored in this block.
  if (!(phasor_index_ > block_start && phasor_index_ <= i)) {
    detail::CanonicalAnchor(components_, dt_s_, block_start, phasor_re_.data(), phasor_im_.data());
    phasor_index_ = block_start;
  }
  const int64_t steps = i - phasor_index_ + 1;
  const bool v = detail::CanonicalRun(gain_, amp_.data(), cos_w_.data(), sin_w_.data(), phasor_re_.data(),
                                      phasor_im_.data(), k, phasor_index_, steps, false, nullptr);
  phasor_index_ = i + 1;
  return v;
}

// ---------------------------------------------------------------- fit

std::vector<int64_t> UniformModel::HeldTransitions() const {
  std::vector<int64_t> out;
  bool previous = false;
  for (size_t r = 0; r < run_start_.size(); ++r) {
    if (run_value_[r] == kUnknownValue) continue;
    const bool v = run_value_[r] != 0;
    if (v != previous) out.push_back(run_start_[r]);
    previous = v;
  }
  return out;
}

void UniformModel::Refit() {
  const int64_t n = sample_count_;
  int64_t known = 0, ones = 0;
  ForEachRun(run_start_, run_value_, n, [&](int64_t b, int64_t e, uint8_t v) {
    if (v != kUnknownValue) known += e - b;
    if (v == 1) ones += e - b;
  });
  gain_ = known > 0 ? static_cast<double>(ones) / static_cast<double>(known) : 0.5;
  components_.clear();

  // Candidate bins: [1, n/2] ∩ [first_bin, last_bin] ∩ {k : min_p <= n·dt/k <= max_p}.
  int64_t k_lo = std::max<int64_t>(1, options_.first_bin);
  int64_t k_hi = n / 2;
  if (options_.last_bin > 0) k_hi = std::min(k_hi, options_.last_bin);
  const double span = static_cast<double>(n) * dt_s_;
  auto period = [&](int64_t k) { return span / static_cast<double>(k); };
  if (options_.max_period_s > 0) {  // period(k) <= max  <=>  k >= span/max
    const double lo = std::ceil(std::min(span / options_.max_period_s, static_cast<double>(n) + 1));
    int64_t k = std::max<int64_t>(1, static_cast<int64_t>(lo));
    while (k > 1 && period(k - 1) <= options_.max_period_s) --k;
    while (k <= n && period(k) > options_.max_period_s) ++k;
    k_lo = std::max(k_lo, k);
  }
  if (options_.min_period_s > 0) {  // period(k) >= min  <=>  k <= span/min
    int64_t k = static_cast<int64_t>(std::floor(std::min(span / options_.min_period_s, static_cast<double>(n) + 1)));
    while (k >= 1 && period(k) < options_.min_period_s) --k;
    while (k + 1 <= n && period(k + 1) >= options_.min_period_s) ++k;
    k_hi = std::min(k_hi, k);
  }

  const size_t order = static_cast<size_t>(options_.order);
  if (order > 0 && known > 0 && k_lo <= k_hi) {
    detail::FftScratch& scratch = detail::FftScratch::ForThisThread(static_cast<size_t>(n));
    double* x = scratch.input();
    ForEachRun(run_start_, run_value_, n, [&](int64_t b, int64_t e, uint8_t v) {
      std::fill(x + b, x + e, v == kUnknownValue ? gain_ : static_cast<double>(v));
    });
    std::complex<double>* s = scratch.output();
    detail::ForwardR2C(static_cast<size_t>(n), x, s);

    // Top `order` by |S|^2 (descending), ties by lower bin: one pass.
    std::vector<std::pair<double, int64_t>> top;
    top.reserve(order + 1);
    for (int64_t k = k_lo; k <= k_hi; ++k) {
      const double m = std::norm(s[k]);
      if (top.size() == order && !(m > top.back().first)) continue;
      if (top.size() == order) top.pop_back();
      auto pos = top.end();
      while (pos != top.begin() && std::prev(pos)->first < m) --pos;
      top.insert(pos, {m, k});
    }
    // |S| at rounding-noise level (constant signals) is no component.
    const double noise = 1e-24 * static_cast<double>(n) * static_cast<double>(n);
    for (const auto& [m, k] : top) {
      if (!(m > noise)) continue;
      const bool nyquist = 2 * k == n;
      Component c;
      c.period_s = period(k);
      c.amplitude = (nyquist ? 1.0 : 2.0) * std::abs(s[k]) / static_cast<double>(n);
      c.phase_rad = -std::arg(s[k]);
      if (c.phase_rad <= -std::numbers::pi) c.phase_rad = std::numbers::pi;
      components_.push_back(c);
    }
  }
  RebuildCanonical();
  const std::vector<int64_t> model = detail::CanonicalTransitions(gain_, components_, amp_, cos_w_, sin_w_,
                                                          slope_, dt_s_, block_log2_, n);
  outliers_ = OutlierSet(OutlierSet::SymmetricDifference(HeldTransitions(), model));
}

void UniformModel::Update() { Refit(); }
void UniformModel::Update(int64_t order) {
  UniformOptions o = options_;
  o.order = order;
  Update(o);
}
void UniformModel::Update(const UniformOptions& options) {
  if (auto error = options.Validate()) throw std::invalid_argument("UniformModel: " + *error);
  options_ = options;
  Refit();
}

// ---------------------------------------------------------------- queries

double UniformModel::Estimate(double t_s) const {
  return Clamp01(EvaluateRaw(gain_, components_, t_s - t0_s_));
}

int64_t UniformModel::IndexOf(double t_s) const {
  const double x = std::floor((t_s - t0_s_) / dt_s_ + 0.5);
  constexpr double kLimit = 4.0e18;
  if (!(x > -kLimit)) return -static_cast<int64_t>(kLimit);  // also NaN
  if (x > kLimit) return static_cast<int64_t>(kLimit);
  return static_cast<int64_t>(x);
}

SampleState UniformModel::Retrieve(double t_s) const {
  if (!std::isfinite(t_s)) return SampleState::kUnknown;
  return RetrieveSample(IndexOf(t_s));
}

std::vector<SampleState> UniformModel::Reconstruct(double t_a_s, double t_b_s) const {
  if (!std::isfinite(t_a_s) || !std::isfinite(t_b_s)) {
    throw std::invalid_argument("UniformModel::Reconstruct: times must be finite");
  }
  const int64_t a = IndexOf(t_a_s), b = IndexOf(t_b_s);
  if (b < a) return {};
  return ReconstructSamples(a, b - a + 1);
}

std::vector<SampleState> UniformModel::ReconstructSamples(int64_t first, int64_t count) const {
  if (count < 0 || count > kMaxSamples) throw std::length_error("UniformModel::ReconstructSamples: bad count");
  std::vector<SampleState> out(static_cast<size_t>(count), SampleState::kUnknown);
  const int64_t lo = std::max<int64_t>(first, 0), hi = std::min(first + count, sample_count_);
  if (lo >= hi) return out;
  size_t r = static_cast<size_t>(std::upper_bound(run_start_.begin(), run_start_.end(), lo) -
                                 run_start_.begin() - 1);
  for (int64_t i = lo; i < hi; ++r) {
    const int64_t end = std::min(r + 1 < run_start_.size() ? run_start_[r + 1] : sample_count_, hi);
    std::fill(out.begin() + (i - first), out.begin() + (end - first), static_cast<SampleState>(run_value_[r]));
    i = end;
  }
  return out;
}

// ---------------------------------------------------------------- add

void UniformModel::Add(SampleState state) {
  const uint8_t v = static_cast<uint8_t>(state);
  if (v > kUnknownValue) throw std::invalid_argument("UniformModel::Add: invalid SampleState value");
  if (sample_count_ >= kMaxSamples) throw std::length_error("UniformModel::Add: sample limit reached");
  const int64_t i = sample_count_;
  const bool model = ModelStateAt(i);
  const bool held = v == kUnknownValue ? last_known_ : v != 0;
  gaps_.AppendValue(i, v == kUnknownValue);
  outliers_.AppendValue(i, held != model);
  AppendRun(i, v);
  last_known_ = held;
  ++sample_count_;
}

// ---------------------------------------------------------------- persistence

namespace {
constexpr uint8_t kFormatVersion = 1;
}  // namespace

void UniformModel::Serialize(ByteWriter& out) const {
  out.U8(kFormatVersion);
  out.F64(t0_s_);
  out.F64(dt_s_);
  out.VarU64(static_cast<uint64_t>(sample_count_));
  out.U8(static_cast<uint8_t>(block_log2_));
  out.VarU64(static_cast<uint64_t>(options_.order));
  out.F64(options_.min_period_s);
  out.F64(options_.max_period_s);
  out.VarU64(static_cast<uint64_t>(options_.first_bin));
  out.VarU64(static_cast<uint64_t>(options_.last_bin));
  out.F64(gain_);
  out.VarU64(components_.size());
  for (const Component& c : components_) {
    out.F64(c.period_s);
    out.F64(c.amplitude);
    out.F64(c.phase_rad);
  }
  outliers_.Serialize(out);
  gaps_.Serialize(out);
}

UniformModel UniformModel::Deserialize(ByteReader& in) {
  const uint8_t version = in.U8();
  if (version != kFormatVersion) {
    in.Fail("uniform model: unsupported format version " + std::to_string(version));
  }
  const double t0 = in.F64();
  if (!std::isfinite(t0)) in.Fail("uniform model: t0 is not finite");
  const double dt = in.F64();
  if (!std::isfinite(dt) || !(dt > 0)) in.Fail("uniform model: sample period must be finite and > 0");
  const uint64_t n = in.VarU64();
  if (n > static_cast<uint64_t>(kMaxSamples)) {
    in.Fail("uniform model: sample count " + std::to_string(n) + " exceeds the limit " +
            std::to_string(kMaxSamples));
  }
  const uint8_t block_log2 = in.U8();
  if (block_log2 < kMinBlockLog2 || block_log2 > kMaxBlockLog2) {
    in.Fail("uniform model: evaluation block 2^" + std::to_string(block_log2) + " out of range");
  }
  UniformOptions o;
  const uint64_t order = in.VarU64();
  if (order > static_cast<uint64_t>(UniformOptions::kMaxOrder)) {
    in.Fail("uniform model: order " + std::to_string(order) + " exceeds " +
            std::to_string(UniformOptions::kMaxOrder));
  }
  o.order = static_cast<int64_t>(order);
  o.min_period_s = in.F64();
  o.max_period_s = in.F64();
  const uint64_t first_bin = in.VarU64(), last_bin = in.VarU64();
  if (first_bin > (uint64_t{1} << 50) || last_bin > (uint64_t{1} << 50)) in.Fail("uniform model: bin range out of range");
  o.first_bin = static_cast<int64_t>(first_bin);
  o.last_bin = static_cast<int64_t>(last_bin);
  if (auto error = o.Validate()) in.Fail("uniform model options: " + *error);

  UniformModel m(t0, dt, o);
  m.sample_count_ = static_cast<int64_t>(n);
  m.block_log2_ = block_log2;
  m.gain_ = in.F64();
  if (!(m.gain_ >= 0.0 && m.gain_ <= 1.0)) in.Fail("uniform model: gain must be in [0, 1]");
  const size_t at_count = in.offset();
  const uint64_t count = in.ReadCount(24, "uniform model components");
  if (count > order) {
    in.FailAt(at_count, "uniform model: " + std::to_string(count) + " components exceed the order " +
                            std::to_string(order));
  }
  m.components_.resize(static_cast<size_t>(count));
  for (Component& c : m.components_) {
    c.period_s = in.F64();
    c.amplitude = in.F64();
    c.phase_rad = in.F64();
    if (!std::isfinite(c.period_s) || !(c.period_s > 0)) in.Fail("uniform model: component period must be finite and > 0");
    if (!std::isfinite(c.amplitude) || !(c.amplitude >= 0)) in.Fail("uniform model: component amplitude must be finite and >= 0");
    if (!(c.phase_rad > -std::numbers::pi && c.phase_rad <= std::numbers::pi)) {
      in.Fail("uniform model: component phase must be in (-pi, pi]");
    }
  }
  m.outliers_ = OutlierSet::Deserialize(in, m.sample_count_, "uniform model outlier set");
  m.gaps_ = OutlierSet::Deserialize(in, m.sample_count_, "uniform model gap set");

  // Rebuild the stored signal: s_h = s' XOR e, then the runs with the gaps.
  m.RebuildCanonical();
  const std::vector<int64_t> model = detail::CanonicalTransitions(
      m.gain_, m.components_, m.amp_, m.cos_w_, m.sin_w_, m.slope_, dt, block_log2, m.sample_count_);
  const std::vector<int64_t> held = OutlierSet::SymmetricDifference(model, m.outliers_.boundaries());
  const std::span<const int64_t> gaps = m.gaps_.boundaries();
  size_t h = 0, g = 0;
  bool value = false, in_gap = false;
  int64_t position = 0;
  for (;;) {
    while (h < held.size() && held[h] == position) value = (++h & 1) != 0;
    while (g < gaps.size() && gaps[g] == position) in_gap = (++g & 1) != 0;
    if (in_gap && h > 0 && held[h - 1] == position) {
      in.Fail("uniform model: outlier set and gap set are inconsistent (state changes inside a gap at sample " +
              std::to_string(position) + ")");
    }
    if (position < m.sample_count_) m.AppendRun(position, in_gap ? kUnknownValue : static_cast<uint8_t>(value));
    const int64_t next = std::min(h < held.size() ? held[h] : m.sample_count_, g < gaps.size() ? gaps[g] : m.sample_count_);
    if (next >= m.sample_count_) break;
    position = next;
  }
  m.last_known_ = value;
  return m;
}

}  // namespace evermap::spectral
