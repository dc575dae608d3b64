#include "evermap/temporal/registration.h"

#include <nanoflann.hpp>

#include <cmath>
#include <numbers>
#include <unordered_set>

namespace evermap::temporal {

Cloud VoxelDownsample(const Cloud& cloud, double voxel_m) {
  std::unordered_set<uint64_t> seen;
  seen.reserve(cloud.size());
  Cloud out;
  const double inv = 1.0 / voxel_m;
  for (const Eigen::Vector3f& p : cloud) {
    if (!p.allFinite()) continue;
    const auto cell = [&](float v) {
      return static_cast<uint64_t>(static_cast<int64_t>(std::floor(v * inv)) + (1 << 20)) & 0x1FFFFF;
    };
    const uint64_t key = cell(p.x()) | cell(p.y()) << 21 | cell(p.z()) << 42;
    if (seen.insert(key).second) out.push_back(p);
  }
  return out;
}

Cloud Subsample(const Cloud& cloud, size_t n) {
  if (cloud.size() <= n || n == 0) return cloud;
  Cloud out;
  out.reserve(n);
  const double step = static_cast<double>(cloud.size()) / static_cast<double>(n);
  for (size_t i = 0; i < n; ++i) out.push_back(cloud[static_cast<size_t>(i * step)]);
  return out;
}

namespace {
struct CloudAdaptor {
  const Cloud* cloud;
  size_t kdtree_get_point_count() const { return cloud->size(); }
  float kdtree_get_pt(size_t i, size_t dim) const { return (*cloud)[i][static_cast<int>(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, CloudAdaptor>,
                                                   CloudAdaptor, 3, size_t>;
}  // namespace

struct PointIndex::Impl {
  explicit Impl(Cloud p) : points(std::move(p)), adaptor{&points},
        tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(12)) {
    tree.buildIndex();
  }
  Cloud points;
  CloudAdaptor adaptor;
  KdTree tree;
};

PointIndex::PointIndex(Cloud points) : impl_(std::make_unique<Impl>(std::move(points))) {}
PointIndex::~PointIndex() = default;
PointIndex::PointIndex(PointIndex&&) noexcept = default;
PointIndex& PointIndex::operator=(PointIndex&&) noexcept = default;
const Cloud& PointIndex::points() const { return impl_->points; }

bool PointIndex::Nearest(const Eigen::Vector3f& q, size_t& index, float& dist2) const {
  if (impl_->points.empty()) return false;
  nanoflann::KNNResultSet<float, size_t> result(1);
  result.init(&index, &dist2);
  impl_->tree.findNeighbors(result, q.data(), nanoflann::SearchParams());
  return true;
}

IcpResult AlignPlanar(const PointIndex& target, const Cloud& source, const Pose2D& initial,
                      const RegistrationOptions& o) {
  IcpResult r;
  r.pose = initial;
  if (target.points().empty() || source.empty()) {
    r.reason = "empty cloud";
    return r;
  }
  const Cloud src = Subsample(source, static_cast<size_t>(o.icp_points));
  Pose2D pose = initial;
  double dmax = o.max_correspondence_m;
  size_t inliers = 0;
  double sq_sum = 0.0;
  for (int it = 0; it < o.max_iterations; ++it) {
    r.iterations = it + 1;
    const Eigen::Isometry3f t = ToIsometry(pose).cast<float>();
    const float d2max = static_cast<float>(dmax * dmax);
    // Sums for the planar Procrustes solution.
    Eigen::Vector2d ms = Eigen::Vector2d::Zero(), mt = Eigen::Vector2d::Zero();
    std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> pairs;
    pairs.reserve(src.size());
    sq_sum = 0.0;
    for (const Eigen::Vector3f& p : src) {
      const Eigen::Vector3f q = t * p;
      size_t idx = 0;
      float d2 = 0;
      if (!target.Nearest(q, idx, d2) || d2 > d2max) continue;
      const Eigen::Vector3f& m = target.points()[idx];
      pairs.emplace_back(q.head<2>().cast<double>(), m.head<2>().cast<double>());
      ms += pairs.back().first;
      mt += pairs.back().second;
      sq_sum += d2;
    }
    inliers = pairs.size();
    if (inliers < 3) break;
    ms /= static_cast<double>(inliers);
    mt /= static_cast<double>(inliers);
    double sxx = 0, sxy = 0;  // Σ a·b and Σ a×b of the centred pairs
    for (const auto& [a, b] : pairs) {
      const Eigen::Vector2d ca = a - ms, cb = b - mt;
      sxx += ca.dot(cb);
      sxy += ca.x() * cb.y() - ca.y() * cb.x();
    }
    const double dyaw = std::atan2(sxy, sxx);
    const double c = std::cos(dyaw), s = std::sin(dyaw);
    const Eigen::Vector2d dt = mt - Eigen::Vector2d(c * ms.x() - s * ms.y(), s * ms.x() + c * ms.y());
    // The increment acts in the target frame: pose ← delta ⊕ pose.
    pose = Compose(Pose2D{dt.x(), dt.y(), dyaw}, pose);
    const bool small = dt.norm() < 1e-4 && std::abs(dyaw) < 1e-5;
    if (small && dmax <= o.min_correspondence_m) break;
    dmax = std::max(o.min_correspondence_m, dmax * 0.8);
  }
  r.inlier_fraction = static_cast<double>(inliers) / static_cast<double>(src.size());
  r.rms_m = inliers ? std::sqrt(sq_sum / static_cast<double>(inliers)) : 0.0;
  const Pose2D delta = Between(initial, pose);
  if (r.inlier_fraction < o.min_inlier_fraction) {
    r.reason = "too few inliers";
  } else if (std::hypot(delta.x, delta.y) > o.max_correction_m) {
    r.reason = "correction too large";
  } else if (std::abs(delta.yaw) > o.max_correction_deg * std::numbers::pi / 180) {
    r.reason = "rotation too large";
  } else {
    r.converged = true;
    r.pose = pose;
  }
  return r;
}

}  // namespace evermap::temporal
