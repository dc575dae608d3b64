// N FreMEn states (occupancy cells, visual features) sharing one time base t0
// and one candidate set, in a compact struct-of-arrays form.
//
// Memory layout of SpectralArray (N states, D of them dynamic, M components):
//   gain_q_      uint16[N]    gain = q / 65535 (every state; error ≤ 7.7e-6)
//   dyn_state_   uint32[D]    indices of the dynamic states, increasing
//   dyn_offset_  uint32[D+1]  dynamic state j owns comp_[dyn_offset_[j] ..
//                             dyn_offset_[j+1])
//   comp_        uint64[M]    one component: bits 63..48 candidate index,
//                             47..24 re, 23..0 im, where re = a·cos φ and
//                             im = a·sin φ are signed 24-bit fixed point in
//                             [-1, 1] (step 1.2e-7; |a| ≤ 1 since s ∈ [0, 1])
// plus the shared candidate periods (fixed, independent of N). So a static
// state (order 0 or never changing) costs 2 bytes and an order-n state
// 2 + 4 + 4 + 8n = 8n + 10 bytes (budget: 8n + 16). Outliers are not stored
// here (they belong to the outlier set).
//
// Prediction at t: cos/sin of every candidate once (CandidateSet::Phasors),
// then p_i = gain_i + Σ (re·cos_c + im·sin_c): two multiply-adds and a table
// lookup per component, one pass over the arrays.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "evermap/core/byte_io.h"
#include "evermap/spectral/nonuniform_model.h"

namespace evermap::spectral {

// One observation of a state: its index in the array and a value in [0, 1].
struct StateValue {
  uint32_t state = 0;
  double value = 0.0;
};

// A state and its estimate at some time (top-k answers).
struct ScoredState {
  uint32_t state = 0;
  double estimate = 0.0;
};

class SpectralArray {
 public:
  SpectralArray() = default;

  size_t size() const { return gain_q_.size(); }
  size_t dynamic_count() const { return dyn_state_.size(); }
  size_t component_count() const { return comp_.size(); }
  double t0_s() const { return t0_s_; }
  const CandidateSet& candidates() const { return candidates_; }

  // Dequantised gain and components of one state (O(log D) lookup).
  double Gain(size_t state) const { return gain_q_.at(state) * (1.0 / 65535.0); }
  std::vector<IndexedComponent> ComponentsOf(size_t state) const;
  double EstimateRaw(size_t state, double t_s) const;
  double Estimate(size_t state, double t_s) const { return Clamp01(EstimateRaw(state, t_s)); }

  // Clamped estimates of all states at t; out.size() must equal size().
  void PredictAll(double t_s, std::span<float> out) const;
  std::vector<float> PredictAll(double t_s) const;
  // The k states with the highest estimate at t, highest first (ties: lower
  // index first); fewer if size() < k.
  std::vector<ScoredState> TopK(double t_s, size_t k) const;
  // Indices (increasing) of the states whose estimate at t is >= threshold.
  std::vector<uint32_t> AboveThreshold(double t_s, double threshold) const;

  // The same states renumbered: state s of this array is state new_index[s]
  // of the result (gains and components move with their state; prediction
  // of a state is unchanged). DataError unless new_index is a permutation
  // of 0..size()-1.
  SpectralArray Renumbered(std::span<const uint32_t> new_index) const;

  // Bytes held: the per-state arrays (by size) plus FixedBytes().
  size_t MemoryBytes() const;
  // The part independent of the states: the object and its candidate table.
  size_t FixedBytes() const;

  // Layout, version 1:
  //   u8 version = 1, f64 t0_s,
  //   f64 base_period_s, VarU64 harmonics, F64Vector extra_periods_s,
  //   VarU64 N, u16[N] gains,
  //   VarU64 D, D × (u32 state index, VarU64 component count ≥ 1),
  //   u64[Σ counts] components (as in comp_)
  void Serialize(ByteWriter& writer) const;
  // DataError unless: options valid, t0 finite, indices strictly increasing
  // and < N, counts ≥ 1, candidate indices < candidates, no candidate twice
  // in one state, every byte used.
  static SpectralArray Deserialize(ByteReader& reader);

 private:
  friend class SpectralArrayBuilder;
  // Candidate cos/sin at t, pre-scaled by the fixed-point step.
  void ScaledPhasors(double t_s, std::vector<double>& cos_q, std::vector<double>& sin_q) const;

  double t0_s_ = 0.0;
  NonUniformOptions options_;  // candidate definition (order/min span unused)
  CandidateSet candidates_;
  std::vector<uint16_t> gain_q_;
  std::vector<uint32_t> dyn_state_;
  std::vector<uint32_t> dyn_offset_{0};
  std::vector<uint64_t> comp_;
};

// Accumulates observations of N states, then Finish() fits every state like a
// NonUniformModel with the same options and t0 and packs the result.
//
// Observation times must be non-decreasing (DataError otherwise); equal
// times form one observation epoch. A state that is not mentioned at some
// time is a gap (never a 0). Never-observed states get `unobserved_gain`.
//
// Memory: a state that never changes costs 32 bytes here and no spectral
// sums: it keeps its first value, its observation count and the epochs it
// was observed in as runs of consecutive epochs (the current run inline,
// earlier runs 12 bytes each in a shared pool). Only on its first change
// (a value different from the first) does a state get the exact sums of a
// NonUniformModel (8 + 32·C bytes, C = candidates); they are backfilled by
// replaying its earlier epochs from the shared epoch-time table (8 bytes per
// distinct observation time). The candidate phasors are computed once per
// epoch and shared by every dynamic state observed at that time.
class SpectralArrayBuilder {
 public:
  // ConfigError if options are invalid. Without t0, t0 = first observation.
  SpectralArrayBuilder(size_t num_states, NonUniformOptions options,
                       std::optional<double> t0_s = std::nullopt);

  // Appends `count` never-observed states (indices size() ..
  // size() + count - 1), so a caller can number states as it discovers them
  // and feed observations as they arrive. ConfigError beyond 2^32 - 2 states.
  void AddStates(size_t count);

  // DataError for a state index >= size(), a value outside [0, 1], a
  // non-finite time or a time earlier than the previous one.
  void Add(double t_s, uint32_t state, double value);
  void Add(double t_s, std::span<const StateValue> observations);

  // Fits every state with `order` (default: options.order). Never mutates.
  SpectralArray Finish() const { return Finish(options_.order); }
  SpectralArray Finish(int order, double unobserved_gain = 0.5) const;

  size_t size() const { return first_value_.size(); }
  size_t dynamic_count() const { return dyn_sum_.size(); }
  uint64_t ObservationCount(size_t state) const { return count_.at(state); }
  size_t MemoryBytes() const;

 private:
  static constexpr uint32_t kNone = 0xFFFFFFFFu;
  struct Run {
    uint32_t first, last, next;
  };
  void EnterEpoch(double t_s);
  void Observe(uint32_t state, double value);
  const double* EpochPhasors();  // cos[C] then sin[C] at the current epoch
  void MakeDynamic(uint32_t state);
  void Accumulate(uint32_t dyn, const double* phasors, double value, double weight);

  NonUniformOptions options_;
  CandidateSet candidates_;
  std::optional<double> t0_s_;
  std::vector<double> epoch_time_;
  std::vector<double> phasors_;  // 2C, valid when phasor_epoch_ == current
  uint32_t phasor_epoch_ = kNone;
  // Per state.
  std::vector<double> first_value_;
  std::vector<uint32_t> count_, first_epoch_, run_start_, last_epoch_, run_head_, dyn_;
  std::vector<Run> runs_;
  // Per dynamic state: value sum and 4C sums (s0_re, s0_im, s1_re, s1_im).
  std::vector<double> dyn_sum_;
  std::vector<double> dyn_acc_;
};

}  // namespace evermap::spectral
