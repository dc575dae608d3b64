#include "soak_office.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace evermap::soak {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kCore = 180;
constexpr int kMovable = 80;
constexpr double kSwitch = 0.15;        // movable on <-> off per day
constexpr double kRearrange = 1.0 / 30; // per node per day
constexpr double kRearrangedShare = 0.4;

std::array<uint8_t, 32> RandomDescriptor(std::mt19937_64& rng) {
  std::array<uint8_t, 32> d{};
  for (size_t i = 0; i < d.size(); i += 8) {
    const uint64_t bits = rng();
    for (size_t b = 0; b < 8; ++b) d[i + b] = static_cast<uint8_t>(bits >> (8 * b));
  }
  return d;
}

}  // namespace

vision::EquirectCamera SoakCamera() { return vision::EquirectCamera(1024, 320, -30 * kDeg, 45 * kDeg); }

OfficeFeature OfficeNode::NewFeature(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> azimuth(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> elevation(-25 * kDeg, 40 * kDeg);
  std::uniform_real_distribution<double> range(1.5, 6.0);
  const double a = azimuth(rng), e = elevation(rng), r = range(rng);
  OfficeFeature f;
  f.position_m = Eigen::Vector3d(pose_.x, pose_.y, 0.0) +
                 r * Eigen::Vector3d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
  f.descriptor = RandomDescriptor(rng);
  ++created_;
  return f;
}

OfficeNode::OfficeNode(const Pose2D& pose, std::mt19937_64& rng) : pose_(pose) {
  for (int i = 0; i < kCore; ++i) core_.push_back(NewFeature(rng));
  std::bernoulli_distribution on(0.5);
  for (int i = 0; i < kMovable; ++i) {
    movable_.push_back(NewFeature(rng));
    movable_.back().on = on(rng);
  }
}

size_t OfficeNode::movable_on() const {
  return static_cast<size_t>(std::count_if(movable_.begin(), movable_.end(),
                                           [](const OfficeFeature& f) { return f.on; }));
}

void OfficeNode::Step(int day, std::mt19937_64& rng) {
  std::bernoulli_distribution flip(kSwitch);
  for (OfficeFeature& f : movable_) {
    if (flip(rng)) f.on = !f.on;
  }
  if (std::bernoulli_distribution(kRearrange)(rng)) {
    std::bernoulli_distribution moved(kRearrangedShare);
    for (OfficeFeature& f : movable_) {
      if (moved(rng)) f = NewFeature(rng);  // the old one is gone for good
    }
  }
  std::erase_if(transient_, [&](const OfficeFeature& f) { return f.last_day < day; });
  const size_t visible = core_.size() + movable_on() + transient_.size();
  const double share = std::uniform_real_distribution<double>(0.05, 0.20)(rng);
  const int fresh = static_cast<int>(std::lround(share * static_cast<double>(visible)));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < fresh; ++i) {
    OfficeFeature f = NewFeature(rng);
    const double kind = u(rng);
    int life = 1;
    if (kind >= 0.9) {
      life = std::uniform_int_distribution<int>(10, 60)(rng);
    } else if (kind >= 0.6) {
      life = std::uniform_int_distribution<int>(2, 7)(rng);
    }
    f.last_day = day + life - 1;
    transient_.push_back(f);
  }
}

vision::SphericalView OfficeNode::View(const Pose2D& camera, std::mt19937_64& rng) const {
  const vision::EquirectCamera cam = SoakCamera();
  std::vector<vision::ViewKeypoint> keypoints;
  vision::DescriptorMatrix descriptors(vision::DescriptorKind::kBinary, 32);
  std::normal_distribution<double> pixel_noise(0.0, 0.3);
  std::uniform_int_distribution<int> flips(0, 8), bit(0, 255), octave(0, 3);
  std::uniform_real_distribution<float> response(1e-4f, 1e-2f);
  const double c = std::cos(camera.yaw), s = std::sin(camera.yaw);
  auto see = [&](const OfficeFeature& f, double p) {
    if (!std::bernoulli_distribution(p)(rng)) return;
    const Eigen::Vector3d d = f.position_m - Eigen::Vector3d(camera.x, camera.y, 0.0);
    const Eigen::Vector3d b(c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z());  // Rz(-yaw) d
    const std::optional<vision::Pixel> px = cam.BearingToPixel(b);
    if (!px) return;
    vision::ViewKeypoint k;
    k.pixel = {px->u + pixel_noise(rng), std::clamp(px->v + pixel_noise(rng), 0.0, cam.height() - 1.0)};
    if (k.pixel.u < -0.5) k.pixel.u += cam.width();
    if (k.pixel.u >= cam.width() - 0.5) k.pixel.u -= cam.width();
    k.response = response(rng);
    k.octave = octave(rng);
    k.size_px = 31.0f * std::pow(1.2f, static_cast<float>(k.octave));
    std::array<uint8_t, 32> row = f.descriptor;
    for (int i = flips(rng); i > 0; --i) {
      const int b2 = bit(rng);
      row[static_cast<size_t>(b2 / 8)] ^= static_cast<uint8_t>(1u << (b2 % 8));
    }
    keypoints.push_back(k);
    descriptors.AppendBinary(row);
  };
  for (const OfficeFeature& f : core_) see(f, 0.92);
  for (const OfficeFeature& f : movable_) {
    if (f.on) see(f, 0.9);
  }
  for (const OfficeFeature& f : transient_) see(f, 0.9);
  return vision::SphericalView(cam, vision::DetectorKind::kOrbUpright, std::move(keypoints),
                               std::move(descriptors));
}

}  // namespace evermap::soak
