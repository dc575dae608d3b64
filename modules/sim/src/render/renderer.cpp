// Renderer: glue between the Embree scene, the cached camera rays, and the
// shader (see renderer.h for the contracts).
#include "evermap/sim/renderer.h"

#include <cmath>
#include <cstring>
#include <limits>

#include "render/embree_scene.h"
#include "render/frame_pool.h"
#include "render/image_tracer.h"
#include "render/ray_cache.h"
#include "render/shading.h"
#include "renderer_checks.h"

namespace evermap::sim {

using render::kNoPrim;

struct Renderer::Impl {
  explicit Impl(const Scene& scene) : embree(scene.boxes), shader(scene) {}
  render::EmbreeScene embree;
  render::Shader shader;
  const render::RayCache& rays = render::SharedRayCache();
};

namespace {

// Whether all lanes of a tile are on the image (lane k is pixel
// (u0 + k % 4, v0 + k / 4)).
bool AllValid(const render::TileHits& hits) {
  bool all = true;
  for (int k = 0; k < render::TileHits::kLanes; ++k) all &= hits.valid[k];
  return all;
}

// Shades a tile and writes its valid pixels into a BGR image (black where
// nothing is hit).
void StoreTile(const render::Shader& shader, const render::TileHits& hits, std::uint8_t* bgr) {
  constexpr int kN = render::TileHits::kLanes;
  render::Rgb colour[kN];
  shader.ShadeTile(hits, colour);
  std::uint8_t rgb[3 * kN];
  render::EncodeSrgbN(colour, kN, rgb);
  if (AllValid(hits)) {  // interior tile: 4 rows of 4 adjacent pixels
    for (int row = 0; row < 4; ++row) {
      std::uint8_t* px = bgr + 3 * hits.pixel[4 * row];
      const std::uint8_t* src = rgb + 12 * row;
      for (int k = 0; k < 4; ++k) {
        px[3 * k] = src[3 * k + 2];
        px[3 * k + 1] = src[3 * k + 1];
        px[3 * k + 2] = src[3 * k];
      }
    }
    return;
  }
  for (int k = 0; k < kN; ++k) {
    if (!hits.valid[k]) continue;
    std::uint8_t* px = bgr + 3 * hits.pixel[k];
    px[0] = rgb[3 * k + 2];
    px[1] = rgb[3 * k + 1];
    px[2] = rgb[3 * k];
  }
}

}  // namespace

Renderer::Renderer(const Scene& scene)
    : impl_(std::make_unique<Impl>(scene)), pose_region_(internal::PoseRegionOf(scene)) {}
Renderer::~Renderer() = default;

cv::Mat Renderer::RenderPanorama(const Eigen::Isometry3d& camera_pose,
                                 const vision::EquirectCamera& camera) const {
  CheckPose(camera_pose, "panorama camera pose");
  const auto rays = impl_->rays.Panorama(camera);
  cv::Mat out;
  out.allocator = render::FramePool();
  out.create(camera.height(), camera.width(), CV_8UC3);
  auto* bgr = out.ptr<std::uint8_t>();
  const render::Shader& shader = impl_->shader;
  render::TraceImage(impl_->embree, *rays, camera_pose, std::numeric_limits<float>::infinity(),
                     [&](const render::TileHits& hits) {
                       StoreTile(shader, hits, bgr);
                     });
  return out;
}

cv::Mat Renderer::RenderPanoramaIds(const Eigen::Isometry3d& camera_pose,
                                    const vision::EquirectCamera& camera) const {
  CheckPose(camera_pose, "panorama camera pose");
  const auto rays = impl_->rays.Panorama(camera);
  cv::Mat out(camera.height(), camera.width(), CV_32SC1);
  auto* ids = out.ptr<std::int32_t>();
  const render::Shader& shader = impl_->shader;
  render::TraceImage(impl_->embree, *rays, camera_pose, std::numeric_limits<float>::infinity(),
                     [&](const render::TileHits& hits) {
                       for (int k = 0; k < render::TileHits::kLanes; ++k) {
                         if (!hits.valid[k]) continue;
                         const std::uint32_t prim = hits.prim[k];
                         ids[hits.pixel[k]] = prim == kNoPrim ? 0 : static_cast<std::int32_t>(shader.ObjectId(prim));
                       }
                     });
  return out;
}

RgbdFrame Renderer::RenderRgbd(const Eigen::Isometry3d& camera_pose, const PinholeCamera& camera,
                               double max_range_m) const {
  CheckPose(camera_pose, "RGB-D camera pose");
  internal::CheckMaxRange(max_range_m, "RGB-D max_range_m");
  const auto rays = impl_->rays.Pinhole(camera);
  RgbdFrame frame;
  frame.colour.allocator = render::FramePool();
  frame.depth.allocator = render::FramePool();
  frame.colour.create(camera.height, camera.width, CV_8UC3);
  frame.depth.create(camera.height, camera.width, CV_32FC1);
  auto* bgr = frame.colour.ptr<std::uint8_t>();
  auto* depth = frame.depth.ptr<float>();
  const auto max_depth = static_cast<float>(max_range_m);
  const render::Shader& shader = impl_->shader;
  // The colour camera sees beyond the depth sensor's range, so rays are not
  // cut at max_range_m; only the depth is.
  render::TraceImage(impl_->embree, *rays, camera_pose, std::numeric_limits<float>::infinity(),
                     [&](const render::TileHits& hits) {
                       StoreTile(shader, hits, bgr);
                       constexpr int kN = render::TileHits::kLanes;
                       float d[kN];
                       for (int k = 0; k < kN; ++k) {
                         const float z = hits.t[k] * hits.bearing_x[k];  // along the optical axis
                         d[k] = hits.prim[k] != kNoPrim && z <= max_depth ? z : 0.0f;
                       }
                       if (AllValid(hits)) {
                         for (int row = 0; row < 4; ++row) {
                           std::memcpy(depth + hits.pixel[4 * row], d + 4 * row, 4 * sizeof(float));
                         }
                         return;
                       }
                       for (int k = 0; k < kN; ++k) {
                         if (hits.valid[k]) depth[hits.pixel[k]] = d[k];
                       }
                     });
  return frame;
}

std::vector<RayHit> Renderer::Cast(const std::vector<Ray>& rays, double max_range_m) const {
  internal::CheckMaxRange(max_range_m, "ray max_range_m");
  internal::CheckRays(*this, rays);
  std::vector<RayHit> out(rays.size());
  const auto t_far = static_cast<float>(max_range_m);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  alignas(64) RTCRayHit16 packet;
  alignas(64) int valid[16];  // rtcIntersect16 needs a 64-byte aligned mask
  for (std::size_t start = 0; start < rays.size(); start += 16) {
    for (std::size_t k = 0; k < 16; ++k) {
      const std::size_t i = start + k;
      const bool in_range = i < rays.size() && rays[i].direction.squaredNorm() > 0.0;
      valid[k] = in_range ? -1 : 0;
      const Eigen::Vector3d o = in_range ? rays[i].origin : Eigen::Vector3d::Zero();
      const Eigen::Vector3d d = in_range ? rays[i].direction.normalized() : Eigen::Vector3d::UnitX();
      packet.ray.org_x[k] = static_cast<float>(o.x());
      packet.ray.org_y[k] = static_cast<float>(o.y());
      packet.ray.org_z[k] = static_cast<float>(o.z());
      packet.ray.dir_x[k] = static_cast<float>(d.x());
      packet.ray.dir_y[k] = static_cast<float>(d.y());
      packet.ray.dir_z[k] = static_cast<float>(d.z());
      packet.ray.tnear[k] = 0.0f;
      packet.ray.tfar[k] = t_far;
      packet.ray.time[k] = 0.0f;
      packet.ray.mask[k] = 0xFFFFFFFFU;
      packet.ray.id[k] = static_cast<unsigned>(k);
      packet.ray.flags[k] = 0;
    }
    impl_->embree.Intersect16(valid, packet, /*coherent=*/false);
    for (std::size_t k = 0; k < 16 && start + k < rays.size(); ++k) {
      RayHit& hit = out[start + k];
      if (!valid[k] || packet.hit.primID[k] == kNoPrim) {
        hit = RayHit{kInf, 0};
        continue;
      }
      hit.range = packet.ray.tfar[k];
      hit.object_id = impl_->shader.ObjectId(packet.hit.primID[k]);
    }
  }
  return out;
}

}  // namespace evermap::sim
