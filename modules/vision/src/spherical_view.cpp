#include "evermap/vision/spherical_view.h"

#include <cassert>
#include <cmath>
#include <utility>

#include "evermap/vision/angles.h"

namespace evermap::vision {

SphericalView::SphericalView()
    : camera_(EquirectCamera::FullSphere(1, 1)), detector_(DetectorKind::kOrbUpright) {}

SphericalView::SphericalView(EquirectCamera camera, DetectorKind detector,
                             std::vector<ViewKeypoint> keypoints, DescriptorMatrix descriptors)
    : camera_(camera),
      detector_(detector),
      keypoints_(std::move(keypoints)),
      descriptors_(std::move(descriptors)) {
  assert(keypoints_.size() == descriptors_.rows());
  bearings_.reserve(keypoints_.size());
  for (const ViewKeypoint& k : keypoints_) bearings_.push_back(camera_.PixelToBearing(k.pixel));
}

double SphericalView::Azimuth(size_t i) const {
  const Eigen::Vector3d& b = bearings_[i];
  return WrapToPi(std::atan2(b.y(), b.x()));
}

}  // namespace evermap::vision
