// Hot paths of the vision module: feature extraction from a 1024 x 320
// panorama, 1000 x 1000 binary matching (evermap's kernel and OpenCV's
// BFMatcher for comparison), one query against many stored views, and the
// relative pose RANSAC (planar 2-point and OpenGV's general 5-point) on 500
// synthetic correspondences with 40 % outliers.
// Images: real photos from mrpt-common's datasets laid out as a panorama.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "evermap/vision/features.h"
#include "evermap/vision/matching.h"
#include "evermap/vision/view_shortlist.h"
#include "evermap/vision/relative_pose.h"
#include "evermap/vision/yaw_histogram.h"

namespace {

using namespace evermap::vision;

constexpr int kW = 1024;
constexpr int kH = 320;

cv::Mat Panorama() {
  cv::Mat pano(kH, kW, CV_8UC1, cv::Scalar(0));
  int x = 0;
  for (const char* name : {"stereo-calib/0_left.jpg", "sample-texture-terrain.jpg",
                           "stereo-calib/2_right.jpg"}) {
    const cv::Mat photo =
        cv::imread(std::string("/usr/share/mrpt/datasets/") + name, cv::IMREAD_GRAYSCALE);
    if (photo.empty()) throw std::runtime_error(std::string("cannot read ") + name);
    cv::Mat r;
    cv::resize(photo, r, cv::Size(photo.cols * kH / photo.rows, kH), 0, 0, cv::INTER_AREA);
    const int take = std::min(r.cols, kW - x);
    r(cv::Rect(0, 0, take, kH)).copyTo(pano(cv::Rect(x, 0, take, kH)));
    x += take;
  }
  return pano;
}

ImageView View(const cv::Mat& m) { return {m.data, m.cols, m.rows, m.channels(), m.step[0]}; }

const EquirectCamera kCamera = EquirectCamera::SquarePixels(kW, kH);

// Two views of the same panorama, the second circularly shifted by 100 px.
struct ViewPair {
  SphericalView a, b;
};
const ViewPair& Views() {
  static const ViewPair pair = [] {
    const cv::Mat pano = Panorama();
    cv::Mat shifted;
    cv::hconcat(pano(cv::Rect(kW - 100, 0, 100, kH)), pano(cv::Rect(0, 0, kW - 100, kH)), shifted);
    FeatureExtractor ex{FeatureOptions{}};
    return ViewPair{ex.Extract(View(pano), kCamera), ex.Extract(View(shifted), kCamera)};
  }();
  return pair;
}

DescriptorMatrix RandomBinary(size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  DescriptorMatrix m(DescriptorKind::kBinary, 32);
  m.Reserve(n);
  uint8_t row[32];
  for (size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 32; k += 4) {
      const uint32_t v = rng();
      for (int b = 0; b < 4; ++b) row[k + b] = static_cast<uint8_t>(v >> (8 * b));
    }
    m.AppendBinary(row);
  }
  return m;
}

// Arguments: feature budget, OpenCV threads (0: OpenCV's default).
void BM_ExtractOrbUpright(benchmark::State& state) {
  const cv::Mat pano = Panorama();
  FeatureOptions o;
  o.max_features = static_cast<int>(state.range(0));
  FeatureExtractor ex(o);
  const int threads = cv::getNumThreads();
  if (state.range(1) > 0) cv::setNumThreads(static_cast<int>(state.range(1)));
  size_t n = 0;
  for (auto _ : state) {
    SphericalView v = ex.Extract(View(pano), kCamera);
    n = v.size();
    benchmark::DoNotOptimize(v);
  }
  cv::setNumThreads(threads);
  state.counters["features"] = static_cast<double>(n);
}
BENCHMARK(BM_ExtractOrbUpright)->Args({1000, 0})->Args({1000, 1})->Unit(benchmark::kMillisecond);

// Argument: the HammingKernel (0 auto, 1 portable, 2 popcnt, 3 avx512).
void BM_MatchBinary1000x1000(benchmark::State& state) {
  const ViewPair& v = Views();
  MatchOptions o;
  o.hamming_kernel = static_cast<HammingKernel>(state.range(0));
  if (!HammingKernelAvailable(o.hamming_kernel)) {
    state.SkipWithError("kernel not supported by this CPU");
    return;
  }
  size_t n = 0;
  for (auto _ : state) {
    auto m = MatchDescriptors(v.b.descriptors(), v.a.descriptors(), o);
    n = m.size();
    benchmark::DoNotOptimize(m);
  }
  state.counters["query"] = static_cast<double>(v.b.size());
  state.counters["train"] = static_cast<double>(v.a.size());
  state.counters["matches"] = static_cast<double>(n);
}
BENCHMARK(BM_MatchBinary1000x1000)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

// OpenCV's brute-force Hamming matcher, k = 2 (what a ratio test needs),
// without the mutual check: a lower bound on what it would cost.
void BM_OpenCvBfMatcherKnn2(benchmark::State& state) {
  const ViewPair& v = Views();
  auto to_mat = [](const DescriptorMatrix& d) {
    return cv::Mat(static_cast<int>(d.rows()), 32, CV_8UC1,
                   const_cast<uint8_t*>(d.binary_data().data()))
        .clone();
  };
  const cv::Mat q = to_mat(v.b.descriptors()), t = to_mat(v.a.descriptors());
  cv::BFMatcher matcher(cv::NORM_HAMMING);
  const int threads = cv::getNumThreads();
  cv::setNumThreads(1);
  for (auto _ : state) {
    std::vector<std::vector<cv::DMatch>> knn;
    matcher.knnMatch(q, t, knn, 2);
    benchmark::DoNotOptimize(knn);
  }
  cv::setNumThreads(threads);
}
BENCHMARK(BM_OpenCvBfMatcherKnn2)->Unit(benchmark::kMillisecond);

void BM_YawHistogram(benchmark::State& state) {
  const ViewPair& v = Views();
  const auto m = MatchDescriptors(v.b.descriptors(), v.a.descriptors(), MatchOptions{});
  for (auto _ : state) {
    auto est = EstimateYaw(v.a, v.b, m, YawHistogramOptions{});
    benchmark::DoNotOptimize(est);
  }
  state.counters["matches"] = static_cast<double>(m.size());
}
BENCHMARK(BM_YawHistogram)->Unit(benchmark::kMicrosecond);

// One 1000-feature query against 1000 stored views of range(0) features
// each (random descriptors, exhaustive search, one thread).
// 1000 stored views of `rows` random binary descriptors each.
struct StoredViews {
  explicit StoredViews(size_t rows) {
    for (uint32_t k = 0; k < 1000; ++k) stored.push_back(RandomBinary(rows, k));
    for (const auto& s : stored) ptrs.push_back(&s);
  }
  std::vector<DescriptorMatrix> stored;
  std::vector<const DescriptorMatrix*> ptrs;
};

void BM_MatchAgainst1000Views(benchmark::State& state) {
  const DescriptorMatrix query = Views().a.descriptors();
  const StoredViews views(static_cast<size_t>(state.range(0)));
  const auto& ptrs = views.ptrs;
  for (auto _ : state) {
    auto r = MatchAgainstViews(query, ptrs, MatchOptions{});
    benchmark::DoNotOptimize(r);
  }
  state.counters["pairs_per_s"] = benchmark::Counter(
      static_cast<double>(query.rows()) * static_cast<double>(state.range(0)) * 1000.0,
      benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_MatchAgainst1000Views)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

// The same through the two-pass shortlist (128 probe rows, 32 views in full).
void BM_MatchAgainst1000ViewsShortlist(benchmark::State& state) {
  const DescriptorMatrix query = Views().a.descriptors();
  const StoredViews views(static_cast<size_t>(state.range(0)));
  const auto& ptrs = views.ptrs;
  for (auto _ : state) {
    auto r = MatchAgainstViewsShortlisted(query, ptrs, MatchOptions{}, ShortlistOptions{});
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_MatchAgainst1000ViewsShortlist)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

// 500 bearing pairs: points 2-10 m away, B at 1 m and 40 deg of yaw from A,
// 0.05 deg of noise, 40 % of the query bearings replaced by random ones.
struct Correspondences {
  std::vector<Eigen::Vector3d> a, b;
};
Correspondences MakeCorrespondences() {
  std::mt19937_64 rng(17);
  std::normal_distribution<double> n(0.0, 1.0), noise(0.0, 0.05 * 3.14159265358979 / 180);
  std::uniform_real_distribution<double> depth(2.0, 10.0), u01(0.0, 1.0);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d t(0.8, 0.6, 0.0);
  auto unit = [&] { return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized(); };
  auto perturb = [&](const Eigen::Vector3d& f) {
    return (Eigen::AngleAxisd(noise(rng), unit()) * f).normalized();
  };
  Correspondences c;
  while (c.a.size() < 500) {
    const Eigen::Vector3d dir = unit();
    if (std::abs(dir.z()) > 0.8) continue;
    const Eigen::Vector3d xa = depth(rng) * dir;
    c.a.push_back(perturb(dir));
    c.b.push_back(perturb((r.transpose() * (xa - t)).normalized()));
    if (u01(rng) < 0.4) c.b.back() = unit();
  }
  return c;
}

void BM_RelativePose500(benchmark::State& state) {
  const Correspondences c = MakeCorrespondences();
  RelativePoseOptions o;
  o.model = state.range(0) == 0 ? PoseModel::kPlanar : PoseModel::kGeneral;
  std::mt19937_64 rng(o.seed);
  int inliers = 0;
  for (auto _ : state) {
    const RelativePose p = EstimateRelativePose(c.a, c.b, o, rng);
    if (p.status != PoseStatus::kOk) throw std::runtime_error("relative pose benchmark: no pose");
    inliers = p.inliers;
    benchmark::DoNotOptimize(p.yaw_rad);
  }
  state.SetLabel(std::string(PoseModelName(o.model)));
  state.counters["inliers"] = inliers;
}
BENCHMARK(BM_RelativePose500)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
