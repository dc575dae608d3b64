// Transfer of a view into a node frame by a yaw: bearings rotate, pixels
// follow through the camera model, descriptors stay.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <vector>

#include "evermap/map/view_transfer.h"

namespace evermap::map {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kWidth = 1024.0;

// 40 features spread over the image, each with its own descriptor (row i is
// filled with i), so a reordered or altered descriptor shows.
vision::SphericalView GridView(vision::DescriptorKind kind = vision::DescriptorKind::kBinary) {
  const vision::EquirectCamera camera(1024, 320, -0.5235987755982988, 0.7853981633974483);
  const bool binary = kind == vision::DescriptorKind::kBinary;
  std::vector<vision::ViewKeypoint> keypoints;
  vision::DescriptorMatrix d(kind, binary ? 32 : 128);
  for (int i = 0; i < 40; ++i) {
    keypoints.push_back({{25.3 * i + 3.0, 7.5 * i + 1.0}, 1.0f + 0.5f * static_cast<float>(i),
                         7.0f + static_cast<float>(i % 5), i % 3});
    if (binary) {
      d.AppendBinary(std::vector<uint8_t>(32, static_cast<uint8_t>(i)));
    } else {
      d.AppendFloat(std::vector<float>(128, 0.25f * static_cast<float>(i)));
    }
  }
  return vision::SphericalView(camera, binary ? vision::DetectorKind::kOrbUpright : vision::DetectorKind::kSift,
                               std::move(keypoints), std::move(d));
}

// Column shift from `a` to `b`, wrapped into [-W/2, W/2].
double ColumnShift(const vision::Pixel& a, const vision::Pixel& b) { return std::remainder(b.u - a.u, kWidth); }

// Everything but the pixel columns and bearings is carried over unchanged.
void ExpectSameFeaturesApartFromAzimuth(const vision::SphericalView& r, const vision::SphericalView& v) {
  EXPECT_TRUE(r.camera() == v.camera());
  EXPECT_EQ(r.detector(), v.detector());
  EXPECT_TRUE(r.descriptors() == v.descriptors());
  for (size_t i = 0; i < v.size(); ++i) {
    EXPECT_NEAR(r.keypoints()[i].pixel.v, v.keypoints()[i].pixel.v, 1e-9) << i;
    EXPECT_EQ(r.keypoints()[i].response, v.keypoints()[i].response) << i;
    EXPECT_EQ(r.keypoints()[i].size_px, v.keypoints()[i].size_px) << i;
    EXPECT_EQ(r.keypoints()[i].octave, v.keypoints()[i].octave) << i;
    EXPECT_NEAR(r.bearings()[i].z(), v.bearings()[i].z(), 1e-12) << i;  // a yaw keeps the elevation
  }
}

TEST(ViewTransfer, RotatesBearingsByTheYaw) {
  const vision::SphericalView v = GridView();
  const double yaw = 0.7;
  const vision::SphericalView r = RotateViewIntoNodeFrame(v, yaw);
  ASSERT_EQ(r.size(), v.size());
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (size_t i = 0; i < v.size(); ++i) {
    EXPECT_LT((r.bearings()[i] - rz * v.bearings()[i]).norm(), 1e-9) << i;
    // A yaw of +psi moves the feature left (azimuth grows): u decreases by W psi / 2 pi, mod W.
    EXPECT_NEAR(-ColumnShift(v.keypoints()[i].pixel, r.keypoints()[i].pixel), kWidth * yaw / (2 * kPi), 1e-6);
  }
  ExpectSameFeaturesApartFromAzimuth(r, v);
}

// Quarter and half turns, whose effect is known without a rotation matrix:
// +90 deg maps (x, y, z) to (-y, x, z) and moves every column W/4 = 256 to
// the left; 180 deg maps it to (-x, -y, z), 512 columns; -90 deg to (y, -x, z).
TEST(ViewTransfer, QuarterAndHalfTurnsMoveFeaturesByKnownColumns) {
  const vision::SphericalView v = GridView();
  struct Turn {
    double yaw;
    double column_shift;                                   // u' - u, wrapped
    Eigen::Vector3d (*expected)(const Eigen::Vector3d&);  // bearing in the node frame
  };
  const Turn turns[] = {
      {kPi / 2, -256.0, [](const Eigen::Vector3d& b) { return Eigen::Vector3d(-b.y(), b.x(), b.z()); }},
      {-kPi / 2, 256.0, [](const Eigen::Vector3d& b) { return Eigen::Vector3d(b.y(), -b.x(), b.z()); }},
      {kPi, 512.0, [](const Eigen::Vector3d& b) { return Eigen::Vector3d(-b.x(), -b.y(), b.z()); }},
  };
  for (const Turn& turn : turns) {
    SCOPED_TRACE(turn.yaw);
    const vision::SphericalView r = RotateViewIntoNodeFrame(v, turn.yaw);
    ASSERT_EQ(r.size(), v.size());
    for (size_t i = 0; i < v.size(); ++i) {
      EXPECT_LT((r.bearings()[i] - turn.expected(v.bearings()[i])).norm(), 1e-9) << i;
      EXPECT_NEAR(std::abs(ColumnShift(v.keypoints()[i].pixel, r.keypoints()[i].pixel)), std::abs(turn.column_shift),
                  1e-6)
          << i;
      if (turn.column_shift != 512.0) {  // +-W/2 is the same shift either way
        EXPECT_NEAR(ColumnShift(v.keypoints()[i].pixel, r.keypoints()[i].pixel), turn.column_shift, 1e-6) << i;
      }
    }
    ExpectSameFeaturesApartFromAzimuth(r, v);
  }
}

TEST(ViewTransfer, IdentityKeepsEveryFeature) {
  for (const vision::DescriptorKind kind : {vision::DescriptorKind::kBinary, vision::DescriptorKind::kFloat}) {
    SCOPED_TRACE(static_cast<int>(kind));
    const vision::SphericalView v = GridView(kind);
    const vision::SphericalView r = RotateViewIntoNodeFrame(v, 0.0);
    ASSERT_EQ(r.size(), v.size());
    for (size_t i = 0; i < v.size(); ++i) {
      EXPECT_LT((r.bearings()[i] - v.bearings()[i]).norm(), 1e-12) << i;
      EXPECT_NEAR(r.keypoints()[i].pixel.u, v.keypoints()[i].pixel.u, 1e-9) << i;
    }
    ExpectSameFeaturesApartFromAzimuth(r, v);
  }
}

TEST(ViewTransfer, RoundTripRestoresTheView) {
  const vision::SphericalView v = GridView();
  const vision::SphericalView back = RotateViewIntoNodeFrame(RotateViewIntoNodeFrame(v, -2.5), 2.5);
  ASSERT_EQ(back.size(), v.size());
  for (size_t i = 0; i < v.size(); ++i) {
    EXPECT_NEAR(ColumnShift(v.keypoints()[i].pixel, back.keypoints()[i].pixel), 0.0, 1e-6) << i;
    EXPECT_LT((back.bearings()[i] - v.bearings()[i]).norm(), 1e-9) << i;
  }
  ExpectSameFeaturesApartFromAzimuth(back, v);
  EXPECT_TRUE(RotateViewIntoNodeFrame(vision::SphericalView(), 1.0).empty());
}

}  // namespace
}  // namespace evermap::map
