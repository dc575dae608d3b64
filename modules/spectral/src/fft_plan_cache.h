// Private: FFTW real-to-complex transforms with plans cached per length.
//
// FFTW's planner (fftw_plan_*, fftw_destroy_plan) is not thread-safe, so
// every planner call in evermap goes through this cache and its mutex.
// Executing an existing plan on NEW arrays (fftw_execute_dft_r2c) is
// thread-safe, provided the arrays have the alignment the plan was made for;
// plans here are made on fftw_malloc'd arrays, so callers must pass
// fftw_malloc'd arrays too - FftScratch provides them.
//
// Planning flags: FFTW_ESTIMATE. Model updates see a new length N every time
// samples were added, and FFTW_MEASURE planning of a 10^6-point transform
// costs far more than the few-percent faster execution it buys (measured on
// the benchmark machine: see bench_spectral_uniform.cpp). ESTIMATE plans do
// not touch the arrays while planning.
#pragma once

#include <complex>
#include <cstddef>

namespace evermap::spectral::detail {

// Per-thread scratch for one r2c transform, SIMD-aligned (fftw_malloc) and
// grown on demand, so repeated fits do not pay for fresh pages each time.
class FftScratch {
 public:
  // This thread's scratch, with room for an n-point transform:
  // input() holds n doubles, output() n/2 + 1 complex values.
  static FftScratch& ForThisThread(size_t n);
  // Frees this thread's scratch (it is re-created on the next use).
  static void ReleaseThisThread();

  double* input() { return input_; }
  std::complex<double>* output() { return output_; }

  FftScratch() = default;
  ~FftScratch();
  FftScratch(const FftScratch&) = delete;
  FftScratch& operator=(const FftScratch&) = delete;

 private:
  void Reserve(size_t n);
  double* input_ = nullptr;
  std::complex<double>* output_ = nullptr;
  size_t capacity_ = 0;  // n of the largest transform the buffers fit
};

// out[k] = Σ_j in[j]·exp(−2πi·j·k/n) for k = 0..n/2 (FFTW's forward r2c,
// unnormalised). `in` (n doubles, preserved) and `out` must be fftw_malloc'd
// (e.g. FftScratch). Thread-safe. n >= 1.
void ForwardR2C(size_t n, const double* in, std::complex<double>* out);

// Number of plans currently cached (for tests).
size_t CachedPlanCount();

}  // namespace evermap::spectral::detail
