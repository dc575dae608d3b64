// Benchmarks of the spectral feature places (temporal/feature_place_map.h;
// target from issue 16): localising one observation of 500 features against
// 8 predicted places of a few thousand features each: <= 20 ms. Also the
// building step (one observation into a place) and the fit of one place.
//
// Synthetic places (no rendering): each holds 400 features seen at every
// observation and 2600 seen now and then (100 of them per observation), so
// after 48 hourly observations F_l holds ~3000 features and each
// observation 500; descriptors are random 32-byte rows with 4 flipped bits
// per sighting. Seeded, so every run measures the same work.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Geometry>

#include "evermap/core/time.h"
#include "evermap/temporal/feature_place_map.h"
#include "evermap/temporal/frame.h"

namespace {

using namespace evermap;
using namespace evermap::temporal;

constexpr int kPlaces = 8;
constexpr int kAlways = 400;
constexpr int kSometimes = 2600;
constexpr int kSometimesPerObservation = 100;

struct Feature {
  Eigen::Vector3d bearing;
  std::array<uint8_t, 32> descriptor;
};

struct Scene {
  std::vector<Feature> always, sometimes;
};

Scene MakeScene(std::mt19937_64& rng) {
  const vision::PinholeIntrinsics k = vision::PinholeIntrinsics::FromHfov(320, 240, 58.0 * std::numbers::pi / 180);
  std::uniform_real_distribution<double> u(0, 319), v(0, 239);
  std::uniform_int_distribution<int> byte(0, 255);
  auto make = [&](int n) {
    std::vector<Feature> out(static_cast<size_t>(n));
    for (Feature& f : out) {
      f.bearing = k.PixelToBearing({u(rng), v(rng)});
      for (uint8_t& b : f.descriptor) b = static_cast<uint8_t>(byte(rng));
    }
    return out;
  };
  return {make(kAlways), make(kSometimes)};
}

vision::FeatureSet Observe(const Scene& s, int observation, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> bit(0, 255);
  std::uniform_real_distribution<double> yaw(-0.03, 0.03);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  vision::FeatureSet set;
  set.descriptors = vision::DescriptorMatrix(vision::DescriptorKind::kBinary, 32);
  auto add = [&](const Feature& f) {
    std::array<uint8_t, 32> d = f.descriptor;
    for (int i = 0; i < 4; ++i) {
      const int j = bit(rng);
      d[static_cast<size_t>(j / 8)] ^= static_cast<uint8_t>(1u << (j % 8));
    }
    set.bearings.push_back((r * f.bearing).normalized());
    set.pixels.push_back({});
    set.descriptors.AppendBinary(d);
  };
  for (const Feature& f : s.always) add(f);
  for (int i = 0; i < kSometimesPerObservation; ++i) {
    add(s.sometimes[static_cast<size_t>((observation * 37 + i * 26) % kSometimes)]);
  }
  return set;
}

Ticks Hour(int h) { return ParseIsoUtc("2026-11-02T00:00") + Ticks{h} * 3600 * kTicksPerSecond; }

struct Fixture {
  std::vector<Scene> scenes;
  FeaturePlaceMap map;
};

const Fixture& Places() {
  static const Fixture fixture = [] {
    Fixture f;
    FeaturePlaceConfig config;
    config.model.prune_single_after_days = 0;
    f.map = FeaturePlaceMap(config);
    std::mt19937_64 rng(16);
    for (int p = 0; p < kPlaces; ++p) {
      f.scenes.push_back(MakeScene(rng));
      f.map.AddPlace({"place" + std::to_string(p), {}});
    }
    for (int h = 0; h < 48; ++h) {
      for (int p = 0; p < kPlaces; ++p) f.map.AddObservation(static_cast<size_t>(p), Hour(h), Observe(f.scenes[static_cast<size_t>(p)], h, rng));
    }
    f.map.Fit();
    return f;
  }();
  return fixture;
}

// Arguments: order, rule (0: threshold 0.5, 1: top 1500).
void BM_LocaliseAgainst8Places(benchmark::State& state) {
  const Fixture& f = Places();
  FeaturePlaceMap map = f.map;
  FeaturePlaceConfig config = map.config();
  if (state.range(1) == 1) {
    config.prediction.rule = PredictionRule::kTopK;
    config.prediction.top_k = 1500;
  }
  map.SetRuntimeOptions(config);
  std::mt19937_64 rng(3);
  const vision::FeatureSet query = Observe(f.scenes[3], 50, rng);
  const double t = ToUnixSeconds(Hour(50));
  const int order = static_cast<int>(state.range(0));
  FeatureLocalisation r;
  for (auto _ : state) {
    r = map.Localise(query, t, order);
    benchmark::DoNotOptimize(r);
  }
  if (r.best != 3) state.SkipWithError("wrong place");
  size_t features = 0, predicted = 0;
  for (size_t p = 0; p < map.size(); ++p) {
    features += map.place(p).feature_count();
    predicted += r.scores[p].predicted;
  }
  state.counters["query_features"] = static_cast<double>(query.size());
  state.counters["features_per_place"] = static_cast<double>(features) / kPlaces;
  state.counters["predicted_per_place"] = static_cast<double>(predicted) / kPlaces;
  state.counters["verified_best"] = r.scores[3].verified;
  state.counters["place_KiB"] = static_cast<double>(map.place(0).Memory().total()) / 1024.0;
}
BENCHMARK(BM_LocaliseAgainst8Places)->Args({0, 0})->Args({4, 0})->Args({4, 1})->Unit(benchmark::kMillisecond);

void BM_AddObservation(benchmark::State& state) {
  const Fixture& f = Places();
  FeaturePlaceConfig config;
  config.model.prune_single_after_days = 0;
  std::mt19937_64 rng(5);
  int h = 48;
  FeaturePlace place = f.map.place(0);
  for (auto _ : state) {
    place.AddObservation(Hour(h), Observe(f.scenes[0], h, rng), config);
    ++h;
  }
  state.counters["features"] = static_cast<double>(place.feature_count());
}
BENCHMARK(BM_AddObservation)->Unit(benchmark::kMillisecond)->Iterations(50);

void BM_FitPlace(benchmark::State& state) {
  const Fixture& f = Places();
  FeaturePlace place = f.map.place(0);
  for (auto _ : state) place.Fit(f.map.config().model);
  state.counters["features"] = static_cast<double>(place.feature_count());
  state.counters["observations"] = static_cast<double>(place.observation_count());
}
BENCHMARK(BM_FitPlace)->Unit(benchmark::kMillisecond);

}  // namespace
