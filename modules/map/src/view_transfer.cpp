#include "evermap/map/view_transfer.h"

#include <Eigen/Geometry>
#include <vector>

namespace evermap::map {

vision::SphericalView RotateViewIntoNodeFrame(const vision::SphericalView& view, double yaw_rad) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::vector<vision::ViewKeypoint> keypoints;
  keypoints.reserve(view.size());
  vision::DescriptorMatrix descriptors(view.descriptors().kind(), view.descriptors().dims());
  descriptors.Reserve(view.size());
  for (size_t i = 0; i < view.size(); ++i) {
    const std::optional<vision::Pixel> p = view.camera().BearingToPixel(r * view.bearings()[i]);
    if (!p) continue;
    vision::ViewKeypoint k = view.keypoints()[i];
    k.pixel = *p;
    keypoints.push_back(k);
    if (view.descriptors().is_binary()) {
      descriptors.AppendBinary(view.descriptors().BinaryRow(i));
    } else {
      descriptors.AppendFloat(view.descriptors().FloatRow(i));
    }
  }
  return vision::SphericalView(view.camera(), view.detector(), std::move(keypoints),
                               std::move(descriptors));
}

}  // namespace evermap::map
