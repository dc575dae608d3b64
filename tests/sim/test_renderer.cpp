// Renderer: geometry against analytic truth (panorama pixels via the
// EquirectCamera convention, RGB-D depth, range rays), determinism, lighting,
// and texture quality (ORB finds many stable features).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <numbers>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "evermap/core/error.h"
#include "evermap/sim/renderer.h"

namespace {

using evermap::sim::Box;
using evermap::sim::Material;
using evermap::sim::PinholeCamera;
using evermap::sim::Ray;
using evermap::sim::Renderer;
using evermap::sim::Scene;
using evermap::sim::Texture;
using evermap::vision::EquirectCamera;
constexpr double kPi = std::numbers::pi;

Box MakeBox(Eigen::Vector3d centre, Eigen::Vector3d half, Texture t, Eigen::Vector3f albedo,
            std::uint32_t seed, std::uint32_t id = 0, double yaw = 0.0) {
  Box b;
  b.centre = centre;
  b.half_size = half;
  b.yaw = yaw;
  b.material = Material{t, albedo, seed, 0.1f};
  b.object_id = id;
  return b;
}

Eigen::Isometry3d Pose(double x, double y, double z, double yaw) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translate(Eigen::Vector3d(x, y, z));
  p.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return p;
}

// A 6 x 5 x 2.7 m office: carpet, ceiling, painted walls with a window,
// posters, two book shelves, desks with screens, chairs, a cabinet, a plant
// and parcels. Object ids start at 100.
Scene SmallOffice(float daylight, float lamps) {
  Scene s;
  const Eigen::Vector3f white(0.8f, 0.78f, 0.72f), wood(0.45f, 0.3f, 0.15f);
  std::uint32_t id = 100;
  auto add = [&](Eigen::Vector3d c, Eigen::Vector3d h, Texture t, Eigen::Vector3f a, double yaw = 0.0) {
    s.boxes.push_back(MakeBox(c, h, t, a, id * 7919U, id, yaw));
    ++id;
  };
  add({0, 0, -0.05}, {3.2, 2.7, 0.05}, Texture::kCarpet, {0.25f, 0.27f, 0.32f});
  add({0, 0, 2.75}, {3.2, 2.7, 0.05}, Texture::kCeiling, {0.85f, 0.85f, 0.82f});
  add({3.05, 0, 1.35}, {0.05, 2.6, 1.4}, Texture::kPaint, white);
  add({-3.05, 0, 1.35}, {0.05, 2.6, 1.4}, Texture::kPaint, white);
  add({0, 2.55, 1.35}, {3.1, 0.05, 1.4}, Texture::kPaint, {0.7f, 0.72f, 0.6f});
  add({0, -2.55, 1.35}, {3.1, 0.05, 1.4}, Texture::kPaint, white);
  add({1.0, -2.49, 1.5}, {0.9, 0.02, 0.7}, Texture::kWindow, {0.9f, 0.9f, 0.9f});
  add({2.99, -1.0, 1.5}, {0.01, 0.35, 0.5}, Texture::kPoster, {0.9f, 0.88f, 0.8f});
  add({2.99, 1.2, 1.4}, {0.01, 0.3, 0.4}, Texture::kPoster, {0.2f, 0.3f, 0.5f});
  add({-2.99, 0.5, 1.5}, {0.01, 0.4, 0.3}, Texture::kPoster, {0.9f, 0.9f, 0.9f});
  add({-1.5, 2.49, 1.6}, {0.3, 0.01, 0.4}, Texture::kPoster, {0.8f, 0.6f, 0.3f});
  add({0.8, 2.3, 0.95}, {0.8, 0.2, 0.95}, Texture::kBooks, wood);
  add({-2.8, -1.2, 0.95}, {0.2, 0.7, 0.95}, Texture::kBooks, wood);
  for (int i = 0; i < 3; ++i) {
    const double x = -1.5 + 1.5 * i;
    add({x, -0.5, 0.73}, {0.6, 0.35, 0.02}, Texture::kWood, wood);
    add({x, -0.6, 0.95}, {0.02, 0.25, 0.17}, Texture::kScreen, {0.1f, 0.2f, 0.5f});
    add({x + 0.3, -0.3, 0.85}, {0.15, 0.1, 0.1}, Texture::kCardboard, {0.5f, 0.35f, 0.18f}, 0.3);
    add({x, 0.2, 0.45}, {0.22, 0.22, 0.05}, Texture::kFabric, {0.1f, 0.2f, 0.45f});
    add({x, 0.42, 0.75}, {0.22, 0.03, 0.3}, Texture::kFabric, {0.1f, 0.2f, 0.45f});
  }
  add({2.7, 1.9, 0.65}, {0.25, 0.3, 0.65}, Texture::kMetal, {0.5f, 0.5f, 0.52f});
  add({-2.5, 2.0, 0.7}, {0.25, 0.25, 0.45}, Texture::kFoliage, {0.15f, 0.45f, 0.1f});
  s.lighting.daylight = daylight;
  s.lighting.lamps = lamps;
  s.lighting.lamp_positions = {{-1.5, -1, 2.6}, {1.5, -1, 2.6}, {-1.5, 1, 2.6}, {1.5, 1, 2.6}};
  return s;
}

double Wrap(double a) { return std::remainder(a, 2 * kPi); }

TEST(Renderer, PanoramaPixelOfBoxFollowsEquirectConvention) {
  const EquirectCamera cam = EquirectCamera::SquarePixels(1024, 320);
  const Eigen::Vector3d eye(0.3, -0.2, 1.1);
  for (const double yaw : {0.0, 0.7, -2.0}) {
    for (const double az_deg : {0.0, 37.0, 90.0, -120.0, 179.5, -179.7, 180.0}) {
      for (const double el_deg : {0.0, 25.0, -40.0}) {
        const double az = az_deg * kPi / 180, el = el_deg * kPi / 180, r = 4.0;
        Scene s;
        const Eigen::Vector3d dir(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
        s.boxes.push_back(MakeBox(eye + r * dir, Eigen::Vector3d::Constant(0.08), Texture::kPlain,
                                  {0.5f, 0.5f, 0.5f}, 1, 7));
        const Renderer renderer(s);
        const cv::Mat ids = renderer.RenderPanoramaIds(Pose(eye.x(), eye.y(), eye.z(), yaw), cam);
        const double u_exp = cam.Column(Wrap(az - yaw)), v_exp = cam.Row(el);
        double du = 0, dv = 0;
        int n = 0;
        for (int v = 0; v < ids.rows; ++v) {
          for (int u = 0; u < ids.cols; ++u) {
            if (ids.at<std::int32_t>(v, u) != 7) continue;
            du += std::remainder(u - u_exp, cam.width());
            dv += v - v_exp;
            ++n;
          }
        }
        SCOPED_TRACE(testing::Message() << "yaw " << yaw << " az " << az_deg << " el " << el_deg);
        ASSERT_GT(n, 4);
        EXPECT_LE(std::abs(du / n), 1.0);
        EXPECT_LE(std::abs(dv / n), 1.0);
      }
    }
  }
}

// Issue 18 row 8: a pose far outside the world used to abort inside Embree.
// Every renderer entry point refuses non-finite poses and poses beyond the
// scene's bounding box plus Renderer::kPoseMarginM, naming the region.
TEST(Renderer, PosesOutsideTheWorldAreDataErrors) {
  const Renderer renderer(SmallOffice(0.5f, 0.5f));
  // The office spans x in [-3.2, 3.2], y in [-2.7, 2.7], z in [-0.1, 2.8].
  const Eigen::AlignedBox3d& region = renderer.PoseRegion();
  EXPECT_NEAR(region.min().x(), -3.2 - Renderer::kPoseMarginM, 1e-9);
  EXPECT_NEAR(region.max().y(), 2.7 + Renderer::kPoseMarginM, 1e-9);
  EXPECT_NEAR(region.max().z(), 2.8 + Renderer::kPoseMarginM, 1e-9);
  const EquirectCamera pano = EquirectCamera::SquarePixels(128, 40);
  const PinholeCamera pinhole;
  const auto message = [](const auto& fn) -> std::string {
    try {
      fn();
    } catch (const evermap::DataError& e) {
      return e.what();
    }
    return "no error";
  };
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(1e20, 4.5, 1.2), Eigen::Vector3d(0, -1004, 1.2),
                                   Eigen::Vector3d(0, 0, 1e9)}) {
    const Eigen::Isometry3d pose = Pose(p.x(), p.y(), p.z(), 0.0);
    const std::string m = message([&] { renderer.RenderPanorama(pose, pano); });
    EXPECT_NE(m.find("panorama camera pose: position ("), std::string::npos) << m;
    EXPECT_NE(m.find("is outside the region the simulator renders: x in [-1003.2, 1003.2], y in [-1002.7, 1002.7], "
                     "z in [-1000.1, 1002.8] m (the world's bounding box plus 1000 m)"),
              std::string::npos)
        << m;
    EXPECT_NE(message([&] { renderer.RenderPanoramaIds(pose, pano); }).find("outside the region"), std::string::npos);
    EXPECT_NE(message([&] { renderer.RenderRgbd(pose, pinhole, 5.0); }).find("RGB-D camera pose: position"),
              std::string::npos);
    EXPECT_NE(message([&] { renderer.Cast({{p, {1, 0, 0}}}, 5.0); }).find("ray 0 origin: position"),
              std::string::npos);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::Isometry3d nan_x = Eigen::Isometry3d::Identity();
  nan_x.translation() = Eigen::Vector3d(nan, 0, 1);
  EXPECT_EQ(message([&] { renderer.RenderPanorama(nan_x, pano); }),
            "panorama camera pose: position (nan, 0, 1) m is not finite");
  EXPECT_EQ(message([&] { renderer.RenderPanorama(Pose(0, 0, 1, nan), pano); }),
            "panorama camera pose: the orientation is not finite");
  EXPECT_EQ(message([&] { renderer.Cast({{{0, 0, 1}, {nan, 0, 0}}}, 5.0); }), "ray 0: direction is not finite");
  EXPECT_EQ(message([&] { renderer.Cast({{{0, 0, 1}, {1, 0, 0}}}, nan); }),
            "ray max_range_m nan: expected a range > 0 m");
  EXPECT_EQ(message([&] { renderer.RenderRgbd(Pose(0, 0, 1, 0), pinhole, -1.0); }),
            "RGB-D max_range_m -1: expected a range > 0 m");
  // Inside the margin, far from every box: rendered, nothing hit.
  const cv::Mat far = renderer.RenderPanoramaIds(Pose(900, 0, 1.2, 0), pano);
  EXPECT_EQ(cv::countNonZero(far), 0);
}

TEST(Renderer, RgbdDepthToPerpendicularWallIsConstant) {
  const PinholeCamera cam;
  for (const double yaw : {0.0, 0.6}) {
    const double d = 3.2;
    const Eigen::Vector3d eye(0.5, 0.2, 1.0);
    const Eigen::Vector3d axis(std::cos(yaw), std::sin(yaw), 0);
    Scene s;
    s.boxes.push_back(MakeBox(eye + (d + 0.05) * axis, {0.05, 20, 20}, Texture::kPaint, {0.7f, 0.7f, 0.7f}, 3,
                              1, yaw));
    const Renderer renderer(s);
    const auto frame = renderer.RenderRgbd(Pose(eye.x(), eye.y(), eye.z(), yaw), cam, 8.0);
    ASSERT_EQ(frame.depth.type(), CV_32FC1);
    ASSERT_EQ(frame.colour.type(), CV_8UC3);
    EXPECT_NEAR(frame.depth.at<float>(120, 160), d, 1e-3);
    for (int v = 0; v < cam.height; v += 7) {
      for (int u = 0; u < cam.width; u += 7) ASSERT_NEAR(frame.depth.at<float>(v, u), d, 1e-3) << u << "," << v;
    }
    const auto far = renderer.RenderRgbd(Pose(eye.x(), eye.y(), eye.z(), yaw), cam, 3.0);
    EXPECT_EQ(cv::countNonZero(far.depth), 0);  // beyond max range
  }
}

TEST(Renderer, CastRangesMatchAnalyticDistances) {
  Scene s;
  s.boxes.push_back(MakeBox({5.1, 0, 0}, {0.1, 10, 10}, Texture::kPlain, {0.5f, 0.5f, 0.5f}, 1, 11));  // x = 5
  s.boxes.push_back(MakeBox({0, -3.1, 0}, {10, 0.1, 10}, Texture::kPlain, {0.5f, 0.5f, 0.5f}, 1, 12));  // y = -3
  const Renderer renderer(s);
  std::vector<Ray> rays;
  std::vector<double> expected;
  std::vector<std::uint32_t> ids;
  for (int i = 0; i < 37; ++i) {  // not a multiple of 16
    const double a = -0.5 + 0.02 * i, e = 0.01 * i - 0.2;
    rays.push_back({{0, 0, 0.3}, 2.5 * Eigen::Vector3d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e))});
    expected.push_back(5.0 / (std::cos(e) * std::cos(a)));
    ids.push_back(11);
  }
  rays.push_back({{1, 1, 0}, {0.3, -1, 0.1}});
  expected.push_back(4.0 * Eigen::Vector3d(0.3, -1, 0.1).norm());
  ids.push_back(12);
  rays.push_back({{0, 0, 0}, {-1, 0.2, 0}});  // misses
  expected.push_back(std::numeric_limits<double>::infinity());
  ids.push_back(0);
  rays.push_back({{0, 0, 0}, {1, 0, 0}});  // beyond max range below
  const auto hits = renderer.Cast(rays, 50.0);
  ASSERT_EQ(hits.size(), rays.size());
  for (std::size_t i = 0; i + 1 < expected.size(); ++i) {
    EXPECT_NEAR(hits[i].range, expected[i], 1e-3) << i;
    EXPECT_EQ(hits[i].object_id, ids[i]) << i;
  }
  EXPECT_TRUE(std::isinf(hits[expected.size() - 1].range));
  EXPECT_EQ(hits[expected.size() - 1].object_id, 0U);
  const auto short_hits = renderer.Cast({rays.back()}, 4.0);
  EXPECT_TRUE(std::isinf(short_hits[0].range));
}

TEST(Renderer, ClosedRoomHasNoHolesAtEdges) {
  // Every ray from inside a closed room hits something, also rays through the
  // shared edges of faces (the camera sits level with desk tops and box edges).
  const Renderer renderer(SmallOffice(0.5f, 1.0f));
  const EquirectCamera cam = EquirectCamera::SquarePixels(2048, 640);
  for (const auto& pose : {Pose(0, 0, 0.75, 0), Pose(0.4, -0.3, 1.2, 0.25), Pose(-1.5, 0.2, 0.95, 1.0)}) {
    const cv::Mat ids = renderer.RenderPanoramaIds(pose, cam);
    EXPECT_EQ(cv::countNonZero(ids == 0), 0);
  }
}

bool SameBytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && a.isContinuous() && b.isContinuous() &&
         std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0;
}

TEST(Renderer, OutputIsBitIdenticalAcrossRunsAndInstances) {
  const Scene s = SmallOffice(0.6f, 1.0f);
  const EquirectCamera cam = EquirectCamera::SquarePixels(1024, 320);
  const auto pose = Pose(0.2, 0.1, 1.2, 0.4);
  const Renderer a(s), b(s);
  const cv::Mat p1 = a.RenderPanorama(pose, cam);
  EXPECT_TRUE(SameBytes(p1, a.RenderPanorama(pose, cam)));
  EXPECT_TRUE(SameBytes(p1, b.RenderPanorama(pose, cam)));
  EXPECT_TRUE(SameBytes(a.RenderPanoramaIds(pose, cam), b.RenderPanoramaIds(pose, cam)));
  const auto f1 = a.RenderRgbd(pose, PinholeCamera{}, 6.0), f2 = b.RenderRgbd(pose, PinholeCamera{}, 6.0);
  EXPECT_TRUE(SameBytes(f1.colour, f2.colour));
  EXPECT_TRUE(SameBytes(f1.depth, f2.depth));
}

TEST(Renderer, DaylightIsBrighterThanDarkNightAndWindowsGlow) {
  const EquirectCamera cam = EquirectCamera::SquarePixels(1024, 320);
  const auto pose = Pose(0, 0, 1.2, 0);
  const Renderer day(SmallOffice(1.0f, 0.0f)), night(SmallOffice(0.0f, 0.0f)), lit(SmallOffice(0.0f, 1.0f));
  cv::Mat gd, gn, gl;
  cv::cvtColor(day.RenderPanorama(pose, cam), gd, cv::COLOR_BGR2GRAY);
  cv::cvtColor(night.RenderPanorama(pose, cam), gn, cv::COLOR_BGR2GRAY);
  cv::cvtColor(lit.RenderPanorama(pose, cam), gl, cv::COLOR_BGR2GRAY);
  EXPECT_GT(cv::mean(gd)[0], cv::mean(gn)[0] + 15);
  EXPECT_GT(cv::mean(gl)[0], cv::mean(gn)[0] + 15);
  // Centre of the upper middle pane of the window (inner face y = -2.47,
  // panes 0.6 x 0.7 m from x = 0.1, z = 0.8), seen from the eye at z = 1.2.
  const auto px = cam.BearingToPixel(Eigen::Vector3d(1.0, -2.47, 1.85 - 1.2));
  ASSERT_TRUE(px.has_value());
  const cv::Mat cd = day.RenderPanorama(pose, cam), cn = night.RenderPanorama(pose, cam);
  const auto at = [&](const cv::Mat& m) {
    return m.at<cv::Vec3b>(static_cast<int>(std::lround(px->v)), static_cast<int>(std::lround(px->u)));
  };
  const cv::Vec3b wd = at(cd), wn = at(cn);
  EXPECT_GT(wd[0], 220);       // bright, bluish-white by day
  EXPECT_GE(wd[0], wd[2]);
  EXPECT_LT(wn[0], 60);        // dark at night
}

std::vector<cv::KeyPoint> Orb(const cv::Mat& bgr, cv::Mat* descriptors) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  std::vector<cv::KeyPoint> kp;
  cv::ORB::create(1000)->detectAndCompute(grey, cv::noArray(), kp, *descriptors);
  return kp;
}

TEST(Renderer, TexturesGiveManyStableOrbFeatures) {
  const Renderer renderer(SmallOffice(0.5f, 1.0f));
  const EquirectCamera cam = EquirectCamera::SquarePixels(1024, 320);
  cv::Mat d1, d2;
  const auto k1 = Orb(renderer.RenderPanorama(Pose(0.1, 0.2, 1.2, 0.3), cam), &d1);
  const auto k2 = Orb(renderer.RenderPanorama(Pose(0.14, 0.23, 1.2, 0.3), cam), &d2);  // 5 cm apart
  std::cout << "ORB keypoints: " << k1.size() << ", " << k2.size() << "\n";
  EXPECT_GE(k1.size(), 300U);
  EXPECT_GE(k2.size(), 300U);
  std::vector<std::vector<cv::DMatch>> knn;
  cv::BFMatcher(cv::NORM_HAMMING).knnMatch(d1, d2, knn, 2);
  int good = 0;
  for (const auto& m : knn) {
    if (m.size() == 2 && m[0].distance < 0.8f * m[1].distance) ++good;
  }
  std::cout << "ratio-test matches: " << good << " / " << knn.size() << "\n";
  EXPECT_GE(good, static_cast<int>(knn.size()) / 2);
}

}  // namespace
