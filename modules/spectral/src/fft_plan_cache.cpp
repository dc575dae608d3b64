#include "fft_plan_cache.h"

#include <fftw3.h>

#include <algorithm>
#include <cstdint>
#include <list>
#include <memory>
#include <mutex>
#include <new>
#include <stdexcept>
#include <unordered_map>
#include <utility>
#include <vector>

namespace evermap::spectral::detail {
namespace {

// The one lock around FFTW's planner (plan creation and destruction).
std::mutex& PlannerMutex() {
  static std::mutex m;
  return m;
}

struct PlanDeleter {
  void operator()(fftw_plan_s* plan) const {
    std::lock_guard lock(PlannerMutex());
    fftw_destroy_plan(plan);
  }
};
using SharedPlan = std::shared_ptr<fftw_plan_s>;

// Least-recently-used cache of plans by length. Lengths change with every
// update of a growing model, so the cache is bounded; a plan evicted while
// another thread still executes it lives on through that thread's
// shared_ptr.
class PlanCache {
 public:
  static constexpr size_t kMaxPlans = 32;

  SharedPlan Get(size_t n) {
    std::vector<SharedPlan> evicted;  // released after unlocking (the deleter locks)
    std::lock_guard lock(PlannerMutex());
    auto it = by_length_.find(n);
    if (it != by_length_.end()) {
      lru_.splice(lru_.begin(), lru_, it->second);
      return it->second->second;
    }
    SharedPlan plan = MakePlan(n);
    lru_.emplace_front(n, plan);
    by_length_[n] = lru_.begin();
    while (lru_.size() > kMaxPlans) {
      evicted.push_back(std::move(lru_.back().second));
      by_length_.erase(lru_.back().first);
      lru_.pop_back();
    }
    return plan;
  }

  size_t size() {
    std::lock_guard lock(PlannerMutex());
    return lru_.size();
  }

 private:
  // Called with the planner mutex held.
  static SharedPlan MakePlan(size_t n) {
    if (n > static_cast<size_t>(INT32_MAX)) throw std::length_error("FFT length exceeds FFTW's int range");
    // Plan on scratch arrays with fftw_malloc's alignment; FFTW_ESTIMATE
    // does not write to them.
    double* in = fftw_alloc_real(n);
    fftw_complex* out = fftw_alloc_complex(n / 2 + 1);
    if (in == nullptr || out == nullptr) {
      fftw_free(in);
      fftw_free(out);
      throw std::bad_alloc();
    }
    fftw_plan plan = fftw_plan_dft_r2c_1d(static_cast<int>(n), in, out, FFTW_ESTIMATE);
    fftw_free(in);
    fftw_free(out);
    if (plan == nullptr) throw std::runtime_error("FFTW could not plan an r2c transform");
    // The deleter locks the mutex, which the caller holds now: never let
    // the shared_ptr die inside this function.
    return SharedPlan(plan, PlanDeleter{});
  }

  std::list<std::pair<size_t, SharedPlan>> lru_;
  std::unordered_map<size_t, std::list<std::pair<size_t, SharedPlan>>::iterator> by_length_;
};

PlanCache& Cache() {
  // Never destroyed: plans may still be released by other static
  // destructors or detached threads during exit.
  static PlanCache* cache = new PlanCache();
  return *cache;
}

thread_local std::unique_ptr<FftScratch> t_scratch;

}  // namespace

FftScratch::~FftScratch() {
  fftw_free(input_);
  fftw_free(output_);
}

void FftScratch::Reserve(size_t n) {
  if (n <= capacity_ && input_ != nullptr) return;
  const size_t cap = std::max(n, capacity_ + capacity_ / 2);
  double* in = fftw_alloc_real(std::max<size_t>(cap, 1));
  fftw_complex* out = fftw_alloc_complex(cap / 2 + 1);
  if (in == nullptr || out == nullptr) {
    fftw_free(in);
    fftw_free(out);
    throw std::bad_alloc();
  }
  fftw_free(input_);
  fftw_free(output_);
  input_ = in;
  output_ = reinterpret_cast<std::complex<double>*>(out);
  capacity_ = cap;
}

FftScratch& FftScratch::ForThisThread(size_t n) {
  if (!t_scratch) t_scratch = std::make_unique<FftScratch>();
  t_scratch->Reserve(n);
  return *t_scratch;
}

void FftScratch::ReleaseThisThread() { t_scratch.reset(); }

void ForwardR2C(size_t n, const double* in, std::complex<double>* out) {
  if (n == 0) return;
  SharedPlan plan = Cache().Get(n);
  // New-array execute: thread-safe; r2c preserves its input by default
  // (FFTW_PRESERVE_INPUT is the default for 1-d r2c), but the API takes a
  // non-const pointer.
  fftw_execute_dft_r2c(plan.get(), const_cast<double*>(in), reinterpret_cast<fftw_complex*>(out));
}

size_t CachedPlanCount() { return Cache().size(); }

}  // namespace evermap::spectral::detail
