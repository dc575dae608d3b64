// Benchmarks of the non-uniform FreMEn model and the spectral array.
//
//   BM_NonUniformAdd/1000000        one Add() of 1,000,000 irregular samples
//                                   with the default 84 harmonic candidates
//                                   (target: <= 200 ms)
//   BM_NonUniformAddExtra           the same plus 4 non-harmonic periods
//   BM_ArrayPredictAll/1000000/4    PredictAll of 1,000,000 order-4 states
//                                   (target: <= 5 ms on one core)
//   BM_ArrayPredictOneByOne         the reference's way: every state
//                                   evaluated alone with its own cos()s
//   BM_ArrayTopK                    top-100 of 1,000,000 states
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "evermap/core/byte_io.h"
#include "evermap/spectral/nonuniform_model.h"
#include "evermap/spectral/spectral_array.h"

namespace {

using evermap::spectral::NonUniformModel;
using evermap::spectral::NonUniformOptions;
using evermap::spectral::SpectralArray;

struct Samples {
  std::vector<double> t, v;
};

Samples IrregularSamples(size_t n) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> step(1.0, 120.0);
  Samples s;
  s.t.resize(n);
  s.v.resize(n);
  double t = 1.7e9;
  for (size_t i = 0; i < n; ++i) {
    t += step(rng);
    s.t[i] = t;
    s.v[i] = std::cos(2 * std::numbers::pi * t / 86400.0) > 0.2 ? 1.0 : 0.0;
  }
  return s;
}

void BM_NonUniformAdd(benchmark::State& state) {
  const Samples s = IrregularSamples(static_cast<size_t>(state.range(0)));
  for (auto _ : state) {
    NonUniformModel m;
    m.Add(s.t, s.v);
    benchmark::DoNotOptimize(m.gain());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_NonUniformAdd)->Arg(1000000)->Unit(benchmark::kMillisecond);

void BM_NonUniformAddExtra(benchmark::State& state) {
  const Samples s = IrregularSamples(static_cast<size_t>(state.range(0)));
  NonUniformOptions o;
  o.extra_periods_s = {86400 * 365.25, 86400 * 29.5, 86400 * 1.03, 3600 * 7.3};
  for (auto _ : state) {
    NonUniformModel m(o);
    m.Add(s.t, s.v);
    benchmark::DoNotOptimize(m.gain());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_NonUniformAddExtra)->Arg(1000000)->Unit(benchmark::kMillisecond);

// An array of n states of order `order`, built from the compact serialized
// form directly (every state dynamic, random candidates and coefficients).
SpectralArray RandomArray(size_t n, int order) {
  std::mt19937_64 rng(777);
  std::uniform_int_distribution<uint32_t> cand(0, 83);
  std::uniform_int_distribution<uint32_t> fixed(0, 0x3FFFFF);
  evermap::ByteWriter w;
  w.U8(1);
  w.F64(1.7e9);
  w.F64(604800.0);
  w.VarU64(84);
  w.F64Vector({});
  w.VarU64(n);
  for (size_t i = 0; i < n; ++i) w.U16(static_cast<uint16_t>(rng() & 0xFFFF));
  const size_t dynamic = order > 0 ? n : 0;
  w.VarU64(dynamic);
  for (size_t i = 0; i < dynamic; ++i) {
    w.U32(static_cast<uint32_t>(i));
    w.VarU64(static_cast<uint64_t>(order));
  }
  for (size_t i = 0; i < n; ++i) {
    const uint64_t base = cand(rng);  // distinct candidates per state: base + 13k mod 84
    for (int k = 0; k < order; ++k) {
      const uint64_t c = (base + static_cast<uint64_t>(k) * 13) % 84;
      w.U64((c << 48) | (static_cast<uint64_t>(fixed(rng)) << 24) | fixed(rng));
    }
  }
  evermap::ByteReader r(w.bytes(), "bench array");
  return SpectralArray::Deserialize(r);
}

void BM_ArrayPredictAll(benchmark::State& state) {
  const SpectralArray a = RandomArray(static_cast<size_t>(state.range(0)),
                                      static_cast<int>(state.range(1)));
  std::vector<float> out(a.size());
  double t = 1.7e9 + 12345.0;
  for (auto _ : state) {
    a.PredictAll(t, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    t += 600.0;
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["bytes/state"] = static_cast<double>(a.MemoryBytes()) / static_cast<double>(a.size());
}
BENCHMARK(BM_ArrayPredictAll)->Args({1000000, 4})->Args({1000000, 0})->Unit(benchmark::kMillisecond);

// One state at a time with its own cos() per component, like the reference.
void BM_ArrayPredictOneByOne(benchmark::State& state) {
  const SpectralArray a = RandomArray(static_cast<size_t>(state.range(0)), 4);
  std::vector<std::vector<evermap::spectral::IndexedComponent>> comps(a.size());
  std::vector<double> gains(a.size());
  for (size_t i = 0; i < a.size(); ++i) {
    comps[i] = a.ComponentsOf(i);
    gains[i] = a.Gain(i);
  }
  const auto periods = a.candidates().periods_s();
  std::vector<float> out(a.size());
  const double dt = 12345.0;
  for (auto _ : state) {
    for (size_t i = 0; i < a.size(); ++i) {
      double p = gains[i];
      for (const auto& c : comps[i]) {
        const double ang = 2 * std::numbers::pi * dt / periods[c.candidate];
        p += c.re * std::cos(ang) + c.im * std::sin(ang);
      }
      out[i] = static_cast<float>(std::clamp(p, 0.0, 1.0));
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ArrayPredictOneByOne)->Arg(1000000)->Unit(benchmark::kMillisecond);

void BM_ArrayTopK(benchmark::State& state) {
  const SpectralArray a = RandomArray(static_cast<size_t>(state.range(0)), 4);
  for (auto _ : state) {
    auto top = a.TopK(1.7e9 + 5000.0, 100);
    benchmark::DoNotOptimize(top.data());
  }
}
BENCHMARK(BM_ArrayTopK)->Arg(1000000)->Unit(benchmark::kMillisecond);

}  // namespace
