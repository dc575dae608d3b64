#include "evermap/spectral/spectral_array.h"

#include <algorithm>
#if defined(__x86_64__)
#include <emmintrin.h>
#endif
#include <cmath>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <string>

#include "evermap/core/error.h"
#include "evermap/core/options.h"

namespace evermap::spectral {

namespace {

constexpr uint8_t kArrayVersion = 1;
constexpr double kFixedScale = 8388607.0;  // 2^23 − 1
constexpr double kFixedStep = 1.0 / kFixedScale;
constexpr double kGainStep = 1.0 / 65535.0;

int64_t ToFixed(double x) {
  return static_cast<int64_t>(std::lround(std::clamp(x, -1.0, 1.0) * kFixedScale));
}
uint64_t Pack(uint32_t candidate, double re, double im) {
  return (static_cast<uint64_t>(candidate) << 48) |
         ((static_cast<uint64_t>(ToFixed(re)) & 0xFFFFFFu) << 24) |
         (static_cast<uint64_t>(ToFixed(im)) & 0xFFFFFFu);
}
inline uint32_t CandidateOf(uint64_t w) { return static_cast<uint32_t>(w >> 48); }
inline double ReOf(uint64_t w) { return static_cast<double>(static_cast<int64_t>(w << 16) >> 40); }
inline double ImOf(uint64_t w) { return static_cast<double>(static_cast<int64_t>(w << 40) >> 40); }

uint16_t QuantiseGain(double g) {
  return static_cast<uint16_t>(std::lround(std::clamp(g, 0.0, 1.0) * 65535.0));
}

std::string Num(double v) { return config::FormatNumber(v); }

}  // namespace

// ---------------------------------------------------------------- SpectralArray

std::vector<IndexedComponent> SpectralArray::ComponentsOf(size_t state) const {
  std::vector<IndexedComponent> out;
  const auto it = std::lower_bound(dyn_state_.begin(), dyn_state_.end(), state);
  if (it == dyn_state_.end() || *it != state) return out;
  const size_t j = static_cast<size_t>(it - dyn_state_.begin());
  for (uint32_t e = dyn_offset_[j]; e < dyn_offset_[j + 1]; ++e) {
    const uint64_t w = comp_[e];
    out.push_back({CandidateOf(w), ReOf(w) * kFixedStep, ImOf(w) * kFixedStep});
  }
  return out;
}

double SpectralArray::EstimateRaw(size_t state, double t_s) const {
  double p = Gain(state);
  if (dyn_state_.empty()) return p;
  std::vector<double> cos_t(candidates_.size()), sin_t(candidates_.size());
  candidates_.Phasors(t_s - t0_s_, cos_t.data(), sin_t.data());
  for (const IndexedComponent& c : ComponentsOf(state)) {
    p += c.re * cos_t[c.candidate] + c.im * sin_t[c.candidate];
  }
  return p;
}

void SpectralArray::ScaledPhasors(double t_s, std::vector<double>& cos_q,
                                  std::vector<double>& sin_q) const {
  cos_q.resize(candidates_.size());
  sin_q.resize(candidates_.size());
  candidates_.Phasors(t_s - t0_s_, cos_q.data(), sin_q.data());
  for (size_t c = 0; c < cos_q.size(); ++c) {
    cos_q[c] *= kFixedStep;
    sin_q[c] *= kFixedStep;
  }
}

namespace {

struct PredictArgs {
  const uint16_t* gain_q;
  size_t n;
  const uint32_t* dyn_state;
  const uint32_t* dyn_offset;
  size_t d;
  const uint64_t* comp;
  const double* cs;  // interleaved scaled (cos, sin) per candidate
  float* out;
};

// Estimates fall on either side of the bounds unpredictably, so clamp with
// maxsd/minsd rather than the branches GCC emits for std::clamp.
[[gnu::always_inline]] inline double ClampBranchFree(double p) {
#if defined(__x86_64__)
  return _mm_cvtsd_f64(_mm_min_sd(_mm_max_sd(_mm_set_sd(p), _mm_setzero_pd()), _mm_set_sd(1.0)));
#else
  return Clamp01(p);
#endif
}

[[gnu::always_inline]] inline double Term(uint64_t x, const double* cs) {
  const double* t = cs + 2 * CandidateOf(x);
  return ReOf(x) * t[0] + ImOf(x) * t[1];
}

// Static states are a plain dequantisation; the dynamic ones are visited in
// order, with the common small orders unrolled into independent terms.
[[gnu::always_inline]] inline void PredictKernel(const PredictArgs& a) {
  const uint16_t* const gain_q = a.gain_q;
  const uint32_t* const dyn_state = a.dyn_state;
  const uint32_t* const dyn_offset = a.dyn_offset;
  const uint64_t* const comp = a.comp;
  const double* const cs = a.cs;
  float* const out = a.out;
  size_t i = 0;  // next state to write
  for (size_t j = 0; j < a.d; ++j) {
    const uint32_t s = dyn_state[j];
    for (; i < s; ++i) out[i] = static_cast<float>(gain_q[i] * kGainStep);
    const uint64_t* w = comp + dyn_offset[j];
    const uint32_t count = dyn_offset[j + 1] - dyn_offset[j];
    double p = gain_q[s] * kGainStep;
    switch (count) {
      case 1: p += Term(w[0], cs); break;
      case 2: p += Term(w[0], cs) + Term(w[1], cs); break;
      case 3: p += (Term(w[0], cs) + Term(w[1], cs)) + Term(w[2], cs); break;
      case 4: p += (Term(w[0], cs) + Term(w[1], cs)) + (Term(w[2], cs) + Term(w[3], cs)); break;
      default:
        for (uint32_t e = 0; e < count; ++e) p += Term(w[e], cs);
    }
    out[s] = static_cast<float>(ClampBranchFree(p));
    i = s + 1;
  }
  for (; i < a.n; ++i) out[i] = static_cast<float>(gain_q[i] * kGainStep);
}

void PredictDefault(const PredictArgs& a) { PredictKernel(a); }
#if defined(__x86_64__) && defined(__GNUC__)
#define EVERMAP_HAVE_AVX2_PREDICT 1
__attribute__((target("avx2,fma"))) void PredictAvx2(const PredictArgs& a) { PredictKernel(a); }
#endif

}  // namespace

void SpectralArray::PredictAll(double t_s, std::span<float> out) const {
  if (out.size() != size()) {
    throw std::invalid_argument("SpectralArray::PredictAll: output has " +
                                std::to_string(out.size()) + " entries, array " +
                                std::to_string(size()));
  }
  std::vector<double> cos_q, sin_q;
  ScaledPhasors(t_s, cos_q, sin_q);
  std::vector<double> cs(2 * cos_q.size());
  for (size_t c = 0; c < cos_q.size(); ++c) {
    cs[2 * c] = cos_q[c];
    cs[2 * c + 1] = sin_q[c];
  }
  const PredictArgs args{gain_q_.data(), size(), dyn_state_.data(), dyn_offset_.data(),
                         dyn_state_.size(), comp_.data(), cs.data(), out.data()};
#ifdef EVERMAP_HAVE_AVX2_PREDICT
  static const bool has_avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  if (has_avx2) return PredictAvx2(args);
#endif
  PredictDefault(args);
}

std::vector<float> SpectralArray::PredictAll(double t_s) const {
  std::vector<float> out(size());
  PredictAll(t_s, out);
  return out;
}

std::vector<ScoredState> SpectralArray::TopK(double t_s, size_t k) const {
  const std::vector<float> p = PredictAll(t_s);
  // "a before b" = higher estimate, then lower index.
  const auto better = [](const ScoredState& a, const ScoredState& b) {
    return a.estimate != b.estimate ? a.estimate > b.estimate : a.state < b.state;
  };
  // Min-heap of the best k seen so far: the worst kept one on top.
  std::priority_queue<ScoredState, std::vector<ScoredState>, decltype(better)> heap(better);
  for (size_t i = 0; i < p.size() && k > 0; ++i) {
    const ScoredState s{static_cast<uint32_t>(i), static_cast<double>(p[i])};
    if (heap.size() < k) {
      heap.push(s);
    } else if (better(s, heap.top())) {
      heap.pop();
      heap.push(s);
    }
  }
  std::vector<ScoredState> out;
  out.reserve(heap.size());
  while (!heap.empty()) {
    out.push_back(heap.top());
    heap.pop();
  }
  std::reverse(out.begin(), out.end());
  return out;
}

std::vector<uint32_t> SpectralArray::AboveThreshold(double t_s, double threshold) const {
  const std::vector<float> p = PredictAll(t_s);
  std::vector<uint32_t> out;
  for (size_t i = 0; i < p.size(); ++i) {
    if (static_cast<double>(p[i]) >= threshold) out.push_back(static_cast<uint32_t>(i));
  }
  return out;
}

size_t SpectralArray::FixedBytes() const {
  return sizeof(*this) + candidates_.size() * sizeof(double) +
         options_.extra_periods_s.size() * sizeof(double) + sizeof(uint32_t);  // offset sentinel
}

size_t SpectralArray::MemoryBytes() const {
  return FixedBytes() + gain_q_.size() * sizeof(uint16_t) + dyn_state_.size() * sizeof(uint32_t) +
         (dyn_offset_.size() - 1) * sizeof(uint32_t) + comp_.size() * sizeof(uint64_t);
}

void SpectralArray::Serialize(ByteWriter& w) const {
  w.U8(kArrayVersion);
  w.F64(t0_s_);
  WriteCandidateOptions(w, options_);
  w.VarU64(gain_q_.size());
  w.Reserve(gain_q_.size() * 2 + dyn_state_.size() * 6 + comp_.size() * 8);
  for (uint16_t g : gain_q_) w.U16(g);
  w.VarU64(dyn_state_.size());
  for (size_t j = 0; j < dyn_state_.size(); ++j) {
    w.U32(dyn_state_[j]);
    w.VarU64(dyn_offset_[j + 1] - dyn_offset_[j]);
  }
  for (uint64_t c : comp_) w.U64(c);
}

SpectralArray SpectralArray::Deserialize(ByteReader& r) {
  const size_t start = r.offset();
  const uint8_t version = r.U8();
  if (version != kArrayVersion) {
    r.FailAt(start, "spectral array: unsupported version " + std::to_string(version));
  }
  SpectralArray a;
  a.t0_s_ = r.F64();
  if (!std::isfinite(a.t0_s_)) r.Fail("spectral array: t0 is not finite");
  ReadCandidateOptions(r, "spectral array", a.options_);
  a.options_.order = 0;
  if (auto error = a.options_.Validate()) r.Fail("spectral array options: " + *error);
  a.candidates_ = CandidateSet(a.options_);
  const uint64_t n = r.ReadCount(2, "state gains");
  if (n > 0xFFFFFFFFull) r.Fail("spectral array: more than 2^32 states");
  a.gain_q_.resize(n);
  for (auto& g : a.gain_q_) g = r.U16();
  const uint64_t d = r.ReadCount(5, "dynamic states");
  a.dyn_state_.resize(d);
  a.dyn_offset_.resize(d + 1);
  uint64_t total = 0;
  for (uint64_t j = 0; j < d; ++j) {
    const uint32_t s = r.U32();
    if (s >= n || (j > 0 && s <= a.dyn_state_[j - 1])) {
      r.Fail("spectral array: dynamic state index " + std::to_string(s) +
             " out of range or not increasing");
    }
    const uint64_t count = r.VarU64();
    if (count == 0 || count > a.candidates_.size()) {
      r.Fail("spectral array: state " + std::to_string(s) + ": component count " +
             std::to_string(count) + " not in [1, " + std::to_string(a.candidates_.size()) + "]");
    }
    total += count;
    if (total > r.remaining() / 8) r.Fail("spectral array: components truncated");
    a.dyn_state_[j] = s;
    a.dyn_offset_[j + 1] = static_cast<uint32_t>(total);
  }
  a.comp_.resize(total);
  std::vector<uint32_t> seen(a.candidates_.size(), 0xFFFFFFFFu);
  for (uint64_t j = 0; j < d; ++j) {
    for (uint32_t e = a.dyn_offset_[j]; e < a.dyn_offset_[j + 1]; ++e) {
      const uint64_t w = r.U64();
      const uint32_t c = CandidateOf(w);
      if (c >= a.candidates_.size() || seen[c] == j) {
        r.Fail("spectral array: state " + std::to_string(a.dyn_state_[j]) + ": candidate " +
               std::to_string(c) + " invalid or repeated");
      }
      seen[c] = static_cast<uint32_t>(j);
      a.comp_[e] = w;
    }
  }
  return a;
}

SpectralArray SpectralArray::Renumbered(std::span<const uint32_t> new_index) const {
  const size_t n = size();
  if (new_index.size() != n) {
    throw DataError("spectral array: renumbering of " + std::to_string(new_index.size()) +
                    " states for an array of " + std::to_string(n));
  }
  std::vector<uint8_t> seen(n, 0);
  for (uint32_t i : new_index) {
    if (i >= n || seen[i]) throw DataError("spectral array: renumbering is not a permutation");
    seen[i] = 1;
  }
  SpectralArray out;
  out.t0_s_ = t0_s_;
  out.options_ = options_;
  out.candidates_ = candidates_;
  out.gain_q_.resize(n);
  for (size_t s = 0; s < n; ++s) out.gain_q_[new_index[s]] = gain_q_[s];
  std::vector<uint32_t> order(dyn_state_.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    return new_index[dyn_state_[a]] < new_index[dyn_state_[b]];
  });
  out.dyn_state_.reserve(dyn_state_.size());
  out.dyn_offset_.reserve(dyn_offset_.size());
  out.comp_.reserve(comp_.size());
  for (uint32_t j : order) {
    out.dyn_state_.push_back(new_index[dyn_state_[j]]);
    out.comp_.insert(out.comp_.end(), comp_.begin() + dyn_offset_[j], comp_.begin() + dyn_offset_[j + 1]);
    out.dyn_offset_.push_back(static_cast<uint32_t>(out.comp_.size()));
  }
  return out;
}

// --------------------------------------------------------- SpectralArrayBuilder

SpectralArrayBuilder::SpectralArrayBuilder(size_t num_states, NonUniformOptions options,
                                           std::optional<double> t0_s)
    : options_(std::move(options)), t0_s_(t0_s) {
  config::ThrowIfInvalid(options_, "spectral array options");
  if (t0_s && !std::isfinite(*t0_s)) throw ConfigError("spectral array: t0 must be finite");
  candidates_ = CandidateSet(options_);
  AddStates(num_states);
}

void SpectralArrayBuilder::AddStates(size_t count) {
  const size_t n = size() + count;
  if (n < count || n > 0xFFFFFFFEull) throw ConfigError("spectral array: too many states");
  first_value_.resize(n, 0.0);
  count_.resize(n, 0);
  first_epoch_.resize(n, kNone);
  run_start_.resize(n, kNone);
  last_epoch_.resize(n, kNone);
  run_head_.resize(n, kNone);
  dyn_.resize(n, kNone);
}

void SpectralArrayBuilder::EnterEpoch(double t_s) {
  if (!std::isfinite(t_s)) throw DataError("spectral array: observation time is not finite");
  if (!epoch_time_.empty() && t_s == epoch_time_.back()) return;
  if (!epoch_time_.empty() && t_s < epoch_time_.back()) {
    throw DataError("spectral array: observation time " + Num(t_s) +
                    " is earlier than the previous one " + Num(epoch_time_.back()));
  }
  if (epoch_time_.size() >= kNone - 1) throw DataError("spectral array: too many epochs");
  if (!t0_s_) t0_s_ = t_s;
  if (!std::isfinite(t_s - *t0_s_)) throw DataError("spectral array: time too far from t0");
  epoch_time_.push_back(t_s);
}

void SpectralArrayBuilder::Add(double t_s, uint32_t state, double value) {
  const StateValue one{state, value};
  Add(t_s, std::span<const StateValue>(&one, 1));
}

void SpectralArrayBuilder::Add(double t_s, std::span<const StateValue> observations) {
  for (const StateValue& o : observations) {
    if (o.state >= size()) {
      throw DataError("spectral array: state index " + std::to_string(o.state) +
                      " out of range (" + std::to_string(size()) + " states)");
    }
    if (!(o.value >= 0.0 && o.value <= 1.0)) {
      throw DataError("spectral array: state " + std::to_string(o.state) + ": value " +
                      Num(o.value) + " is not in [0, 1]");
    }
    if (count_[o.state] == kNone) throw DataError("spectral array: too many observations");
  }
  if (observations.empty()) return;
  EnterEpoch(t_s);
  for (const StateValue& o : observations) Observe(o.state, o.value);
}

const double* SpectralArrayBuilder::EpochPhasors() {
  const uint32_t e = static_cast<uint32_t>(epoch_time_.size() - 1);
  if (phasor_epoch_ != e) {
    const size_t c = candidates_.size();
    phasors_.resize(2 * c);
    candidates_.Phasors(epoch_time_[e] - *t0_s_, phasors_.data(), phasors_.data() + c);
    phasor_epoch_ = e;
  }
  return phasors_.data();
}

void SpectralArrayBuilder::Accumulate(uint32_t dyn, const double* phasors, double value,
                                      double weight) {
  const size_t c = candidates_.size();
  double* acc = dyn_acc_.data() + static_cast<size_t>(dyn) * 4 * c;
  const double* co = phasors;
  const double* si = phasors + c;
  const double wv = weight * value;
  for (size_t k = 0; k < c; ++k) {
    acc[k] += weight * co[k];
    acc[c + k] += weight * si[k];
    acc[2 * c + k] += wv * co[k];
    acc[3 * c + k] += wv * si[k];
  }
  dyn_sum_[dyn] += wv;
}

void SpectralArrayBuilder::MakeDynamic(uint32_t s) {
  const size_t c = candidates_.size();
  const uint32_t dyn = static_cast<uint32_t>(dyn_sum_.size());
  dyn_sum_.push_back(0.0);
  dyn_acc_.resize(dyn_acc_.size() + 4 * c, 0.0);
  dyn_[s] = dyn;
  // Replay the epochs of the still-constant history: the current run and the
  // earlier runs in the pool.
  std::vector<double> ph(2 * c);
  const auto replay = [&](uint32_t first, uint32_t last) {
    for (uint32_t e = first; e <= last; ++e) {
      candidates_.Phasors(epoch_time_[e] - *t0_s_, ph.data(), ph.data() + c);
      Accumulate(dyn, ph.data(), first_value_[s], 1.0);
    }
  };
  replay(run_start_[s], last_epoch_[s]);
  for (uint32_t r = run_head_[s]; r != kNone; r = runs_[r].next) replay(runs_[r].first, runs_[r].last);
  run_head_[s] = kNone;
}

void SpectralArrayBuilder::Observe(uint32_t s, double value) {
  const uint32_t e = static_cast<uint32_t>(epoch_time_.size() - 1);
  if (count_[s] == 0) {
    first_value_[s] = value;
    first_epoch_[s] = run_start_[s] = last_epoch_[s] = e;
    count_[s] = 1;
    return;
  }
  ++count_[s];
  if (dyn_[s] == kNone && value == first_value_[s]) {
    if (e == last_epoch_[s] + 1) {
      last_epoch_[s] = e;  // extends the current run
    } else if (e == last_epoch_[s]) {  // a second observation at the same time
      runs_.push_back({e, e, run_head_[s]});
      run_head_[s] = static_cast<uint32_t>(runs_.size() - 1);
    } else {
      runs_.push_back({run_start_[s], last_epoch_[s], run_head_[s]});
      run_head_[s] = static_cast<uint32_t>(runs_.size() - 1);
      run_start_[s] = last_epoch_[s] = e;
    }
    return;
  }
  if (dyn_[s] == kNone) MakeDynamic(s);
  last_epoch_[s] = e;
  Accumulate(dyn_[s], EpochPhasors(), value, 1.0);
}

SpectralArray SpectralArrayBuilder::Finish(int order, double unobserved_gain) const {
  NonUniformOptions o = options_;
  o.order = order;
  config::ThrowIfInvalid(o, "spectral array options");
  if (!(unobserved_gain >= 0.0 && unobserved_gain <= 1.0)) {
    throw ConfigError("spectral array: unobserved gain " + Num(unobserved_gain) +
                      " is not in [0, 1]");
  }
  SpectralArray a;
  a.t0_s_ = t0_s_.value_or(0.0);
  a.options_ = options_;
  a.options_.order = order;
  a.candidates_ = candidates_;
  const size_t n = size();
  const size_t c = candidates_.size();
  a.gain_q_.resize(n);
  for (size_t s = 0; s < n; ++s) {
    if (count_[s] == 0) {
      a.gain_q_[s] = QuantiseGain(unobserved_gain);
      continue;
    }
    if (dyn_[s] == kNone) {
      a.gain_q_[s] = QuantiseGain(first_value_[s]);
      continue;
    }
    const double* acc = dyn_acc_.data() + static_cast<size_t>(dyn_[s]) * 4 * c;
    const SpectralSums sums{count_[s],
                            dyn_sum_[dyn_[s]],
                            epoch_time_[last_epoch_[s]] - epoch_time_[first_epoch_[s]],
                            acc,
                            acc + c,
                            acc + 2 * c,
                            acc + 3 * c};
    a.gain_q_[s] = QuantiseGain(sums.sum / static_cast<double>(sums.count));
    const std::vector<IndexedComponent> comps =
        SelectComponents(candidates_, sums, order, options_.min_span_periods);
    if (comps.empty()) continue;
    a.dyn_state_.push_back(static_cast<uint32_t>(s));
    for (const IndexedComponent& x : comps) a.comp_.push_back(Pack(x.candidate, x.re, x.im));
    a.dyn_offset_.push_back(static_cast<uint32_t>(a.comp_.size()));
  }
  a.dyn_state_.shrink_to_fit();
  a.dyn_offset_.shrink_to_fit();
  a.comp_.shrink_to_fit();
  return a;
}

size_t SpectralArrayBuilder::MemoryBytes() const {
  return sizeof(*this) + first_value_.capacity() * sizeof(double) +
         6 * count_.capacity() * sizeof(uint32_t) +  // count .. dyn

         runs_.capacity() * sizeof(Run) + epoch_time_.capacity() * sizeof(double) +
         (dyn_sum_.capacity() + dyn_acc_.capacity() + phasors_.capacity()) * sizeof(double) +
         candidates_.size() * sizeof(double);
}

}  // namespace evermap::spectral
