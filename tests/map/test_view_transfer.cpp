// Transfer of a view into a node frame by a yaw: bearings rotate, pixels
// follow through the camera model, descriptors stay.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "evermap/map/view_transfer.h"

namespace evermap::map {
namespace {

vision::SphericalView GridView() {
  const vision::EquirectCamera camera(1024, 320, -0.5235987755982988, 0.7853981633974483);
  std::vector<vision::ViewKeypoint> keypoints;
  vision::DescriptorMatrix d(vision::DescriptorKind::kBinary, 32);
  for (int i = 0; i < 40; ++i) {
    keypoints.push_back({{25.3 * i + 3.0, 7.5 * i + 1.0}, 1.0f, 7.0f, 0});
    d.AppendBinary(std::vector<uint8_t>(32, static_cast<uint8_t>(i)));
  }
  return vision::SphericalView(camera, vision::DetectorKind::kOrbUpright, std::move(keypoints),
                               std::move(d));
}

TEST(ViewTransfer, RotatesBearingsByTheYaw) {
  const vision::SphericalView v = GridView();
  const double yaw = 0.7;
  const vision::SphericalView r = RotateViewIntoNodeFrame(v, yaw);
  ASSERT_EQ(r.size(), v.size());
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (size_t i = 0; i < v.size(); ++i) {
    EXPECT_LT((r.bearings()[i] - rz * v.bearings()[i]).norm(), 1e-9) << i;
    EXPECT_NEAR(r.keypoints()[i].pixel.v, v.keypoints()[i].pixel.v, 1e-9);
    // A yaw of +psi moves the feature left (azimuth grows): u decreases by W psi / 2 pi, mod W.
    const double du = std::remainder(v.keypoints()[i].pixel.u - r.keypoints()[i].pixel.u, 1024.0);
    EXPECT_NEAR(du, 1024.0 * yaw / (2 * M_PI), 1e-6);
  }
  EXPECT_TRUE(r.descriptors() == v.descriptors());
}

TEST(ViewTransfer, RoundTripAndIdentity) {
  const vision::SphericalView v = GridView();
  EXPECT_TRUE(RotateViewIntoNodeFrame(v, 0.0).size() == v.size());
  const vision::SphericalView back = RotateViewIntoNodeFrame(RotateViewIntoNodeFrame(v, -2.5), 2.5);
  for (size_t i = 0; i < v.size(); ++i) {
    EXPECT_NEAR(std::remainder(back.keypoints()[i].pixel.u - v.keypoints()[i].pixel.u, 1024.0), 0.0,
                1e-6);
  }
  EXPECT_TRUE(RotateViewIntoNodeFrame(vision::SphericalView(), 1.0).empty());
}

}  // namespace
}  // namespace evermap::map
