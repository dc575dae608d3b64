#include "evermap/vision/equirect_camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/vision/angles.h"

namespace evermap::vision {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(EquirectCamera, ConventionOfArchitectureMd) {
  const EquirectCamera cam = EquirectCamera::FullSphere(360, 180);
  // Column centre u <-> phi = pi - 2 pi (u + 0.5) / W.
  EXPECT_NEAR(cam.Azimuth(179.5), 0.0, 1e-12);        // image centre looks forward
  EXPECT_NEAR(cam.Azimuth(89.5), kPi / 2, 1e-12);     // left quarter looks left (+y)
  EXPECT_NEAR(cam.Azimuth(269.5), -kPi / 2, 1e-12);   // right quarter looks right (-y)
  EXPECT_NEAR(cam.Azimuth(0), kPi - 2 * kPi * 0.5 / 360, 1e-12);
  // Rows: top edge = theta_max, bottom edge = theta_min, linear.
  EXPECT_NEAR(cam.Elevation(-0.5), kPi / 2, 1e-12);
  EXPECT_NEAR(cam.Elevation(179.5), -kPi / 2, 1e-12);
  EXPECT_NEAR(cam.Elevation(89.5), 0.0, 1e-12);

  const Eigen::Vector3d forward = cam.PixelToBearing({179.5, 89.5});
  EXPECT_NEAR((forward - Eigen::Vector3d(1, 0, 0)).norm(), 0.0, 1e-12);
  const Eigen::Vector3d left = cam.PixelToBearing({89.5, 89.5});
  EXPECT_NEAR((left - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, 1e-12);
  const Eigen::Vector3d up = cam.PixelToBearing({10, -0.5});
  EXPECT_NEAR((up - Eigen::Vector3d(0, 0, 1)).norm(), 0.0, 1e-12);
}

TEST(EquirectCamera, SquarePixelsBand) {
  const EquirectCamera cam = EquirectCamera::SquarePixels(1024, 320);
  EXPECT_NEAR(RadToDeg(cam.elevation_max_rad()), 56.25, 1e-12);
  EXPECT_NEAR(RadToDeg(cam.elevation_min_rad()), -56.25, 1e-12);
}

// Every pixel centre (and sub-pixel offsets) maps to a unit bearing and back.
TEST(EquirectCamera, RoundTripOverWholeImage) {
  for (const EquirectCamera& cam :
       {EquirectCamera::FullSphere(512, 256), EquirectCamera::SquarePixels(1024, 320),
        EquirectCamera(640, 200, DegToRad(-30), DegToRad(60))}) {
    double worst = 0;
    for (int v = 0; v < cam.height(); ++v) {
      for (int u = 0; u < cam.width(); ++u) {
        for (double off : {0.0, 0.37, -0.49}) {
          const Pixel p{u + off, v + off};
          const Eigen::Vector3d b = cam.PixelToBearing(p);
          ASSERT_NEAR(b.norm(), 1.0, 1e-12);
          const auto back = cam.BearingToPixel(b);
          ASSERT_TRUE(back.has_value()) << p.u << " " << p.v;
          double du = back->u - p.u;
          ASSERT_GE(back->u, -0.5);
          ASSERT_LT(back->u, cam.width() - 0.5);
          if (du > cam.width() / 2.0) du -= cam.width();  // the seam: -0.5 == W - 0.5
          if (du < -cam.width() / 2.0) du += cam.width();
          worst = std::max({worst, std::abs(du), std::abs(back->v - p.v)});
        }
      }
    }
    EXPECT_LT(worst, 1e-8);
  }
}

TEST(EquirectCamera, BearingToPixelRoundTrip) {
  const EquirectCamera cam = EquirectCamera::SquarePixels(1024, 320);
  for (double phi = -kPi; phi < kPi; phi += 0.01) {
    for (double theta = -0.9; theta <= 0.9; theta += 0.1) {
      const Eigen::Vector3d b(std::cos(theta) * std::cos(phi), std::cos(theta) * std::sin(phi),
                              std::sin(theta));
      const auto p = cam.BearingToPixel(3.0 * b);  // length does not matter
      ASSERT_TRUE(p.has_value());
      EXPECT_NEAR((cam.PixelToBearing(*p) - b).norm(), 0.0, 1e-12);
    }
  }
}

TEST(EquirectCamera, Seam) {
  const EquirectCamera cam = EquirectCamera::SquarePixels(1024, 320);
  // Both image edges are straight back (phi = +-pi).
  EXPECT_NEAR(std::abs(cam.Azimuth(-0.5)), kPi, 1e-12);
  EXPECT_NEAR(std::abs(cam.Azimuth(1023.5)), kPi, 1e-12);
  EXPECT_NEAR((cam.PixelToBearing({-0.5, 100}) - cam.PixelToBearing({1023.5, 100})).norm(), 0, 1e-12);
  // Straight back maps to the left edge, u = -0.5, whichever sign of pi.
  EXPECT_DOUBLE_EQ(cam.Column(kPi), -0.5);
  EXPECT_DOUBLE_EQ(cam.Column(-kPi), -0.5);
  // Columns either side of the seam are neighbours on the sphere.
  const double step = (cam.PixelToBearing({0, 160}) - cam.PixelToBearing({1, 160})).norm();
  EXPECT_NEAR((cam.PixelToBearing({0, 160}) - cam.PixelToBearing({1023, 160})).norm(), step, 1e-12);
  // Just right of back (slightly negative y) is the last column; just left is the first.
  EXPECT_NEAR(cam.BearingToPixel({-1, -1e-3, 0})->u, 1023.5 - 1e-3 * 1024 / (2 * kPi), 1e-6);
  EXPECT_NEAR(cam.BearingToPixel({-1, 1e-3, 0})->u, -0.5 + 1e-3 * 1024 / (2 * kPi), 1e-6);
  // Wrapped column coordinates give the same bearing.
  EXPECT_NEAR((cam.PixelToBearing({-3.25, 50}) - cam.PixelToBearing({1020.75, 50})).norm(), 0, 1e-12);
}

TEST(EquirectCamera, OutsideTheBandHasNoPixel) {
  const EquirectCamera cam = EquirectCamera::SquarePixels(1024, 320);
  EXPECT_FALSE(cam.BearingToPixel({0, 0, 1}).has_value());          // zenith not imaged
  EXPECT_FALSE(cam.BearingToPixel({1, 0, -2}).has_value());         // below the band
  EXPECT_FALSE(cam.BearingToPixel({0, 0, 0}).has_value());          // no direction
  const EquirectCamera full = EquirectCamera::FullSphere(100, 50);
  ASSERT_TRUE(full.BearingToPixel({0, 0, 1}).has_value());           // poles are in a full sphere
  EXPECT_DOUBLE_EQ(full.BearingToPixel({0, 0, 1})->v, -0.5);
  EXPECT_DOUBLE_EQ(full.BearingToPixel({0, 0, -1})->v, 49.5);
}

// The documented sign: a camera yaw of +psi (to the left) moves the scene to
// the right by W psi / 2pi columns.
TEST(EquirectCamera, PositiveYawMovesSceneRight) {
  const EquirectCamera cam = EquirectCamera::SquarePixels(1024, 320);
  const double psi = DegToRad(10);
  const Eigen::Vector3d world(std::cos(0.3), std::sin(0.3), 0.1);
  // Camera rotated by +psi about z: camera-frame bearing = Rz(-psi) * world.
  const Eigen::Vector3d in_cam(std::cos(-psi) * world.x() - std::sin(-psi) * world.y(),
                               std::sin(-psi) * world.x() + std::cos(-psi) * world.y(), world.z());
  const double du = cam.BearingToPixel(in_cam)->u - cam.BearingToPixel(world)->u;
  EXPECT_NEAR(du, 1024 * psi / (2 * kPi), 1e-9);
}

TEST(EquirectCamera, FromConfig) {
  auto load = [](const std::string& text) {
    const auto ini = config::IniFile::FromString("[camera]\n" + text, "camera.ini");
    const EquirectCamera cam = EquirectCamera::FromConfig(ini.Section("camera"));
    ini.ExpectAllConsumed();
    return cam;
  };
  EXPECT_EQ(load("width = 1024\nheight = 320\n"), EquirectCamera::SquarePixels(1024, 320));
  const EquirectCamera band = load("width = 2048\nheight = 1024\nelevation_min_deg = -90\n"
                                   "elevation_max_deg = 90\n");
  EXPECT_EQ(band, EquirectCamera::FullSphere(2048, 1024));
  for (const char* bad : {"width = 1024\n", "width = 1024\nheight = 600\n",
                          "width = 1024\nheight = 320\nelevation_min_deg = -10\n",
                          "width = 1024\nheight = 320\nelevation_min_deg = 10\nelevation_max_deg = 0\n",
                          "width = 1024\nheight = 320\nelevation_min_deg = -100\nelevation_max_deg = 0\n",
                          "width = 10x24\nheight = 320\n"}) {
    EXPECT_THROW(load(bad), ConfigError) << bad;
  }
}

}  // namespace
}  // namespace evermap::vision
