// Uniform FreMEn model: fit of 10^6 samples (order 4, whole candidate range)
// and lossless retrieve throughput. Inputs: the door week (tests/data/door-1hz,
// repeated/truncated to 10^6 samples) and a synthetic periodic signal.
#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "evermap/core/byte_io.h"
#include "evermap/spectral/uniform_model.h"

namespace {

using evermap::spectral::SampleState;
using evermap::spectral::UniformModel;
using evermap::spectral::UniformOptions;

constexpr size_t kSamples = 1000000;

std::string DataPath() {
  std::string here = __FILE__;
  here = here.substr(0, here.find_last_of('/'));
  return here + "/../tests/data/door-1hz/week.txt";
}

const std::vector<SampleState>& DoorMillion() {
  static const std::vector<SampleState> samples = [] {
    std::ifstream in(DataPath());
    if (!in) throw std::runtime_error("cannot read " + DataPath());
    std::vector<SampleState> week;
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty()) week.push_back(line[0] == '1' ? SampleState::kOne : SampleState::kZero);
    }
    std::vector<SampleState> out(kSamples);
    for (size_t i = 0; i < kSamples; ++i) out[i] = week[i % week.size()];
    return out;
  }();
  return samples;
}

// Daily and 8-hour rhythms with 3 % flipped samples.
const std::vector<SampleState>& SyntheticMillion() {
  static const std::vector<SampleState> samples = [] {
    std::mt19937 rng(1);
    std::bernoulli_distribution flip(0.03);
    std::vector<SampleState> out(kSamples);
    for (size_t i = 0; i < kSamples; ++i) {
      const double t = static_cast<double>(i);
      const double v = std::cos(2 * std::numbers::pi * t / 86400.0) + 0.5 * std::cos(2 * std::numbers::pi * t / 28800.0 + 1.0);
      out[i] = ((v > 0.3) != flip(rng)) ? SampleState::kOne : SampleState::kZero;
    }
    return out;
  }();
  return samples;
}

UniformOptions Order(int64_t order, bool reference_bins) {
  UniformOptions o;
  o.order = order;
  if (reference_bins) {
    o.first_bin = 1;
    o.last_bin = 99;
  }
  return o;
}

void Fit(benchmark::State& state, const std::vector<SampleState>& samples, bool reference_bins) {
  const UniformOptions o = Order(state.range(0), reference_bins);
  UniformModel::Fit(0.0, 1.0, samples, o);  // plan and scratch warm-up
  for (auto _ : state) {
    UniformModel m = UniformModel::Fit(0.0, 1.0, samples, o);
    benchmark::DoNotOptimize(m);
  }
  const UniformModel m = UniformModel::Fit(0.0, 1.0, samples, o);
  state.counters["outliers"] = static_cast<double>(m.outliers().size());
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(samples.size()));
}
void BM_FitDoor1M(benchmark::State& s) { Fit(s, DoorMillion(), false); }
void BM_FitDoor1MBins1To99(benchmark::State& s) { Fit(s, DoorMillion(), true); }
void BM_FitSynthetic1M(benchmark::State& s) { Fit(s, SyntheticMillion(), false); }
BENCHMARK(BM_FitDoor1M)->Arg(4)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FitDoor1MBins1To99)->Arg(4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FitSynthetic1M)->Arg(4)->Unit(benchmark::kMillisecond);

// Refit of a loaded model (samples reconstructed from the model itself).
void BM_UpdateDoor1M(benchmark::State& state) {
  UniformModel m = UniformModel::Fit(0.0, 1.0, DoorMillion(), Order(4, false));
  for (auto _ : state) {
    m.Update();
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_UpdateDoor1M)->Unit(benchmark::kMillisecond);

void BM_Deserialize1M(benchmark::State& state) {
  const UniformModel m = UniformModel::Fit(0.0, 1.0, DoorMillion(), Order(4, false));
  evermap::ByteWriter w;
  m.Serialize(w);
  for (auto _ : state) {
    evermap::ByteReader r(w.bytes(), "bench");
    benchmark::DoNotOptimize(UniformModel::Deserialize(r));
  }
  state.counters["bytes"] = static_cast<double>(w.size());
}
BENCHMARK(BM_Deserialize1M)->Unit(benchmark::kMicrosecond);

void Retrieve(benchmark::State& state, const std::vector<SampleState>& samples, bool by_time) {
  const UniformModel m = UniformModel::Fit(0.0, 1.0, samples, Order(4, false));
  std::mt19937_64 rng(5);
  std::vector<int64_t> queries(1 << 16);
  for (auto& q : queries) q = static_cast<int64_t>(rng() % samples.size());
  std::vector<double> times(queries.begin(), queries.end());
  size_t k = 0;
  uint64_t ones = 0;
  for (auto _ : state) {
    const size_t j = k++ & (queries.size() - 1);
    const SampleState s = by_time ? m.Retrieve(times[j]) : m.RetrieveSample(queries[j]);
    ones += s == SampleState::kOne;
  }
  benchmark::DoNotOptimize(ones);
  state.counters["runs"] = static_cast<double>(m.run_count());
  state.SetItemsProcessed(state.iterations());
}
void BM_RetrieveDoor(benchmark::State& s) { Retrieve(s, DoorMillion(), true); }
void BM_RetrieveSampleDoor(benchmark::State& s) { Retrieve(s, DoorMillion(), false); }
void BM_RetrieveSynthetic(benchmark::State& s) { Retrieve(s, SyntheticMillion(), true); }
BENCHMARK(BM_RetrieveDoor);
BENCHMARK(BM_RetrieveSampleDoor);
BENCHMARK(BM_RetrieveSynthetic);

void BM_EstimateOrder4(benchmark::State& state) {
  const UniformModel m = UniformModel::Fit(0.0, 1.0, DoorMillion(), Order(4, false));
  double t = 0, sum = 0;
  for (auto _ : state) {
    sum += m.Estimate(t);
    t += 1.0;
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EstimateOrder4);

void BM_Add(benchmark::State& state) {
  UniformModel m = UniformModel::Fit(0.0, 1.0, DoorMillion(), Order(4, false));
  const auto& s = DoorMillion();
  size_t i = 0;
  for (auto _ : state) {
    m.Add(s[i++ % s.size()]);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Add);

}  // namespace
