// FreMEn spectral model of one state sampled at arbitrary times.
//
// Real robots do not observe on a grid: samples come at arbitrary times,
// with gaps (which are simply absent, never recorded as 0), and values are
// binary states or probabilities in [0, 1]. The model evaluates the
// non-uniform Fourier transform at a fixed set of candidate periods:
//
//   candidates = T/k for k = 1..K (harmonics of the base period T, default
//                one week, K = 84 → down to 2 hours), then the explicit
//                extra periods in the order given.
//
// For every candidate ω = 2π/P it accumulates, with dt = t − t0 in double:
//   S0(ω) = Σ e^{iω·dt}          (the sampling pattern's own spectrum)
//   S1(ω) = Σ s·e^{iω·dt}
// plus n = Σ 1 and Σ s. The gain is the mean μ = Σ s / n over the actual
// samples, and the coefficient of the mean-removed signal is exactly
//   C(ω) = Σ (s − μ)·e^{iω·dt} = S1 − μ·S0,
// so an unevenly covered period does not leak the mean into C. A candidate is
// eligible once the samples span (max dt − min dt) at least
// min_span_periods·P. The model keeps the `order` eligible candidates with
// the largest |C| (ties: lower candidate index first; amplitudes below 1e-9
// are dropped as rounding noise) as components with amplitude a = 2|C|/n and
// phase φ = arg C, i.e.
//   p(t) = μ + Σ a·cos(ω·dt − φ)    (component.h)
// which for uniform samples over whole periods is exactly the FFT model.
//
// Accumulation is exact and order-independent up to rounding, so adding data
// in any batch sizes gives the same model, and the serialized form keeps the
// accumulators, so save → load → add more equals never saving.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "evermap/core/byte_io.h"
#include "evermap/spectral/component.h"

namespace evermap::config {
class IniSection;
}

namespace evermap::spectral {

// Largest accepted K and number of extra periods (keeps candidate indices in
// 16 bits for the spectral array and bounds what a file can ask for).
inline constexpr int kMaxHarmonics = 20000;
inline constexpr int kMaxExtraPeriods = 1000;
inline constexpr int kMaxOrder = 1000;

struct NonUniformOptions {
  double base_period_s = 604800.0;          // T: one week
  int harmonics = 84;                       // K: candidates T/1 .. T/K (0: none)
  std::vector<double> extra_periods_s;      // explicit candidates, each > 0
  int order = 2;                            // components kept
  double min_span_periods = 1.5;            // eligibility: span >= this · period

  // Keys: base_period_s, harmonics, extra_periods_s, order, min_span_periods.
  static NonUniformOptions FromConfig(const config::IniSection& section);
  std::optional<std::string> Validate() const;
};

// The candidate periods of a model (shared by every state of an array).
class CandidateSet {
 public:
  CandidateSet() = default;
  // Assumes options.Validate() passed.
  explicit CandidateSet(const NonUniformOptions& options);

  size_t size() const { return periods_.size(); }
  int harmonics() const { return harmonics_; }
  double base_period_s() const { return base_period_s_; }
  std::span<const double> periods_s() const { return periods_; }

  // cos(ω_c·dt) and sin(ω_c·dt) for every candidate c (arrays of size()).
  // Harmonics use one sincos of the range-reduced base angle and a rotation
  // recurrence; extra periods get their own range-reduced sincos.
  void Phasors(double dt_s, double* cos_out, double* sin_out) const;

 private:
  int harmonics_ = 0;
  double base_period_s_ = 0.0;
  std::vector<double> periods_;
};

// One sample: absolute time in seconds and a value in [0, 1].
struct TimedSample {
  double t_s = 0.0;
  double value = 0.0;
};

// A component referring to a candidate: re = a·cos φ, im = a·sin φ, so
// a·cos(θ − φ) = re·cos θ + im·sin θ.
struct IndexedComponent {
  uint32_t candidate = 0;
  double re = 0.0;
  double im = 0.0;
};

// Read-only view of one state's sums (each array has one entry per candidate).
struct SpectralSums {
  uint64_t count = 0;
  double sum = 0.0;
  double span_s = 0.0;  // max dt − min dt
  const double* s0_re = nullptr;
  const double* s0_im = nullptr;
  const double* s1_re = nullptr;
  const double* s1_im = nullptr;
};

// The `order` eligible candidates with the largest mean-removed coefficient
// (ties: lower index first), in that order of decreasing magnitude. Zero
// coefficients are never selected.
std::vector<IndexedComponent> SelectComponents(const CandidateSet& candidates,
                                               const SpectralSums& sums, int order,
                                               double min_span_periods);

// The candidate-period part of the options (base period, harmonics, extra
// periods) as model and array files store it; the reader bounds harmonics.
void WriteCandidateOptions(ByteWriter& w, const NonUniformOptions& o);
void ReadCandidateOptions(ByteReader& r, std::string_view what, NonUniformOptions& o);

class NonUniformModel {
 public:
  // ConfigError if `options` is invalid. Without `t0_s`, t0 becomes the time
  // of the first sample added.
  explicit NonUniformModel(NonUniformOptions options = {},
                           std::optional<double> t0_s = std::nullopt);

  // DataError for a non-finite time or a value outside [0, 1] (nothing of the
  // batch is added then). The components are refitted after every call.
  void Add(double t_s, double value);
  void Add(std::span<const TimedSample> samples);
  void Add(std::span<const double> t_s, std::span<const double> values);  // same length

  // Refits with another order; no information is lost (FreMEn model update).
  void SetOrder(int order);

  const NonUniformOptions& options() const { return options_; }
  const CandidateSet& candidates() const { return candidates_; }
  std::optional<double> t0_s() const { return t0_s_; }
  uint64_t sample_count() const { return count_; }
  double value_sum() const { return sum_; }
  double span_s() const { return count_ ? max_dt_ - min_dt_ : 0.0; }
  // Mean over the actual samples (0 before any sample).
  double gain() const { return count_ ? sum_ / static_cast<double>(count_) : 0.0; }
  std::span<const Component> components() const { return components_; }
  std::span<const IndexedComponent> indexed_components() const { return indexed_; }
  SpectralSums sums() const;

  // p(t) before clamping, clamped estimate and thresholded state.
  double EstimateRaw(double t_s) const;
  double Estimate(double t_s) const { return Clamp01(EstimateRaw(t_s)); }
  bool State(double t_s) const { return StateOf(Estimate(t_s)); }

  // Layout (little-endian, byte_io encodings), version 1:
  //   u8 version = 1
  //   f64 base_period_s, VarU64 harmonics, F64Vector extra_periods_s,
  //   VarU64 order, f64 min_span_periods
  //   Bool has_t0, [f64 t0_s if has_t0]
  //   VarU64 count, [if count > 0: f64 sum, f64 min_dt, f64 max_dt,
  //                  f64[C] s0_re, f64[C] s0_im, f64[C] s1_re, f64[C] s1_im]
  // where C = harmonics + extra count. Components are refitted on load.
  void Serialize(ByteWriter& writer) const;
  // Validates every field (options rules, finite values, count > 0 ⇔ t0,
  // 0 ≤ sum ≤ count, min_dt ≤ max_dt, |S0| ≤ count, |S1| ≤ sum); DataError.
  static NonUniformModel Deserialize(ByteReader& reader);

 private:
  void AddChecked(const double* t_s, const double* values, size_t n);
  void Refit();

  NonUniformOptions options_;
  CandidateSet candidates_;
  std::optional<double> t0_s_;
  uint64_t count_ = 0;
  double sum_ = 0.0;
  double min_dt_ = 0.0;
  double max_dt_ = 0.0;
  std::vector<double> s0_re_, s0_im_, s1_re_, s1_im_;
  std::vector<IndexedComponent> indexed_;
  std::vector<Component> components_;
};

}  // namespace evermap::spectral
