// The uniform FreMEn model (Krajník et al., ICRA 2014, §III): a binary
// state sampled on a regular grid t_i = t0 + i·Δt, i = 0..N−1, represented
// by the mean (gain) and the `order` most prominent Fourier components of the
// samples, plus an outlier set that makes the representation lossless.
//
// Samples are tri-state: 0, 1 or unknown. An unknown sample is a gap, never
// a 0: it is filled with the mean of the known samples before the FFT (so it
// adds nothing to any non-DC bin), it is kept in its own boundary set, and
// Retrieve() returns kUnknown for it.
//
// Fit: r2c FFT of the N samples (FFTW, plans cached per length); among the
// candidate bins k (default: every bin from the whole span, period N·Δt, down
// to the Nyquist period 2Δt) keep the `order` bins with the largest |S_k|
// (equal |S_k|: lower k first). Bin k becomes the component
//   period_s = N·Δt/k, amplitude = 2|S_k|/N (|S_k|/N at the Nyquist bin),
//   phase_rad = −arg S_k,
// so that p(t) = gain + Σ a·cos(2π(t−t0)/T − φ) interpolates the samples.
// Components with |S_k| <= 1e-12·N (rounding noise, e.g. of a constant
// signal) are dropped, so components().size() <= order.
//
// Losslessness. The model state at sample i, s'(i), is ONE canonical
// function of i (and of the stored gain, components, Δt) used for fit, add,
// update and load: per block of B = 2^block_log2 samples, each component's
// phasor is set exactly (cos/sin) at the block start and rotated by a complex
// multiplication per sample inside the block; s'(i) = (p ≥ 0.5) for that p.
// A block whose start value is farther from 0.5 than the components can move
// within the block (Σ a·min(2, |ω|·(B−1)) plus a margin far above the
// recurrence's rounding error) is decided from its start alone, which is why
// a fit costs O(N·order/B + crossings·B·order) besides the FFT. The outlier
// set O holds the boundaries of e(i) = s_h(i) XOR s'(i), where s_h is the
// measured state with each gap holding the last known state (0 before any).
// Since s'(i) depends only on i and the stored parameters, a loaded model
// recomputes exactly the s' its outliers were made against.
//
// Estimate(t)/State(t) evaluate p(t) directly (EvaluateRaw) for any t, also
// beyond the data. At a sample time they may differ from s'(i) only when p is
// within ~1e-12 of 0.5; Retrieve() is the lossless one. (Cross-machine
// caveat: s' uses std::cos/std::sin at block starts; a libm that rounds
// differently could flip a sample whose p is within an ulp of 0.5.)
//
// Retrieve is O(log runs): fit, update and load build an in-memory index of
// the runs of the stored signal (derived from s' transitions, O and the gap
// set; its size is at most |O| + transitions of s' + 2·gaps) and a query is
// one branch-free binary search.
//
// Serialized layout (ByteWriter, little-endian; see Serialize):
//   U8     format version (1)
//   F64    t0_s (finite)              F64 dt_s (finite, > 0)
//   VarU64 sample_count N (<= kMaxSamples)
//   U8     block_log2 (in [kMinBlockLog2, kMaxBlockLog2])
//   VarU64 order, F64 min_period_s, F64 max_period_s, VarU64 first_bin,
//          VarU64 last_bin            (UniformOptions; must Validate())
//   F64    gain (in [0, 1])
//   VarU64 component count (<= order), then per component
//          F64 period_s (finite, > 0), F64 amplitude (finite, >= 0),
//          F64 phase_rad (in (−π, π])
//   OutlierSet outliers  (Δ-varints, positions < N)
//   OutlierSet gaps      (boundaries of the unknown-sample indicator, < N)
// Everything is validated on load (DataError via ByteReader::Fail), including
// that the reconstructed state never changes inside a gap.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "evermap/core/byte_io.h"
#include "evermap/spectral/component.h"
#include "evermap/spectral/outlier_set.h"

namespace evermap::config {
class IniSection;
}

namespace evermap::spectral {

enum class SampleState : uint8_t { kZero = 0, kOne = 1, kUnknown = 2 };

struct UniformOptions {
  static constexpr int64_t kMaxOrder = 4096;

  int64_t order = 2;           // number of components kept
  double min_period_s = 0.0;   // shortest candidate period; 0 = 2·Δt (Nyquist)
  double max_period_s = 0.0;   // longest candidate period; 0 = the whole span N·Δt
  // Optional explicit bin range [first_bin, last_bin] (0 = not restricted),
  // intersected with the period range; e.g. 1..99 reproduces the reference
  // implementation. Bins depend on N, periods do not: prefer periods.
  int64_t first_bin = 0;
  int64_t last_bin = 0;

  // Keys: order, min_period_s, max_period_s, first_bin, last_bin.
  static UniformOptions FromConfig(const config::IniSection& section);
  std::optional<std::string> Validate() const;
  friend bool operator==(const UniformOptions&, const UniformOptions&) = default;
};

class UniformModel {
 public:
  static constexpr int64_t kMaxSamples = int64_t{1} << 32;
  static constexpr int kMinBlockLog2 = 4;
  static constexpr int kMaxBlockLog2 = 16;
  static constexpr int kDefaultBlockLog2 = 10;

  // An empty model (N = 0) on the grid t0 + i·dt: gain 0.5 (no information),
  // no components; Retrieve() is kUnknown everywhere and State() is true
  // (0.5 >= 0.5). std::invalid_argument for non-finite t0, dt <= 0 or
  // invalid options.
  UniformModel() : UniformModel(0.0, 1.0) {}
  UniformModel(double t0_s, double dt_s, UniformOptions options = {});

  // Builds the model of `samples` (sample i at t0 + i·dt) and fits it.
  static UniformModel Fit(double t0_s, double dt_s, std::span<const SampleState> samples,
                          UniformOptions options = {});

  // clamp(p(t), 0, 1) for any t (prediction outside the data included).
  double Estimate(double t_s) const;
  // Estimate(t) >= 0.5.
  bool State(double t_s) const { return StateOf(Estimate(t_s)); }

  // The stored sample nearest to t (index round((t − t0)/dt)), losslessly;
  // kUnknown for gaps, outside [0, N) and for non-finite t.
  SampleState Retrieve(double t_s) const;
  SampleState RetrieveSample(int64_t i) const {
    if (i < 0 || i >= sample_count_) return SampleState::kUnknown;
    const int64_t* base = run_start_.data();
    size_t len = run_start_.size();
    while (len > 1) {  // last run start <= i (run_start_[0] == 0)
      const size_t half = len / 2;
      base = base[half] <= i ? base + half : base;
      len -= half;
    }
    return static_cast<SampleState>(run_value_[static_cast<size_t>(base - run_start_.data())]);
  }
  // Samples index(t_a) .. index(t_b) inclusive (kUnknown outside [0, N));
  // empty if t_b is before t_a.
  std::vector<SampleState> Reconstruct(double t_a_s, double t_b_s) const;
  std::vector<SampleState> ReconstructSamples(int64_t first, int64_t count) const;

  // Appends a measurement at the next sample time t0 + N·dt, updating the
  // outlier (and gap) set; the components stay as they are until Update().
  void Add(SampleState state);
  // Refits over all stored samples (reconstructed losslessly from the model
  // itself) and recomputes the outlier set; the order may change.
  void Update();
  void Update(int64_t order);
  // Same, with new candidate options.
  void Update(const UniformOptions& options);

  double t0_s() const { return t0_s_; }
  double dt_s() const { return dt_s_; }
  int64_t sample_count() const { return sample_count_; }
  double end_time_s() const { return t0_s_ + static_cast<double>(sample_count_) * dt_s_; }
  const UniformOptions& options() const { return options_; }
  int64_t order() const { return options_.order; }
  double gain() const { return gain_; }
  std::span<const Component> components() const { return components_; }
  const OutlierSet& outliers() const { return outliers_; }
  // Boundaries of the unknown-sample indicator.
  const OutlierSet& gaps() const { return gaps_; }
  int64_t known_count() const { return sample_count_ - gaps_.CountInside(sample_count_); }
  int block_log2() const { return block_log2_; }
  // Size of the retrieval index (number of runs of equal stored state).
  size_t run_count() const { return run_start_.size(); }
  // The canonical model state s'(i) (see above); i in [0, N] (N = next Add).
  bool ModelStateAt(int64_t i) const;

  void Serialize(ByteWriter& out) const;
  static UniformModel Deserialize(ByteReader& in);

 private:
  int64_t IndexOf(double t_s) const;  // round((t − t0)/dt), clamped to int64-safe range
  void AppendRun(int64_t start, uint8_t value);
  void Refit();
  void RebuildCanonical();
  std::vector<int64_t> HeldTransitions() const;  // transitions of s_h from the runs

  double t0_s_ = 0.0;
  double dt_s_ = 1.0;
  int64_t sample_count_ = 0;
  UniformOptions options_;
  int block_log2_ = kDefaultBlockLog2;
  double gain_ = 0.5;
  std::vector<Component> components_;
  OutlierSet outliers_;
  OutlierSet gaps_;
  // Derived: runs of the stored state (values 0, 1, 2 = unknown).
  std::vector<int64_t> run_start_;
  std::vector<uint8_t> run_value_;
  bool last_known_ = false;  // s_h(N−1)
  // Derived: per-component constants of the canonical s'(i) (amplitude,
  // e^{iω} per sample, a·|ω|) and the running phasors for Add() (mutable: a
  // cache of the canonical function, not model state).
  std::vector<double> amp_, cos_w_, sin_w_, slope_;
  mutable std::vector<double> phasor_re_, phasor_im_;
  mutable int64_t phasor_index_ = -1;  // sample the running phasors are at
};

}  // namespace evermap::spectral
