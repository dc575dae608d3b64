// The geometry of one Box, shared by the BVH builder and the shader: its
// corners, face order, face normals and the 2D surface coordinates of a point
// on a face (metres, fixed to the box, so textures stick to the object).
#pragma once

#include <array>
#include <cmath>

#include <Eigen/Core>

#include "evermap/sim/scene.h"

namespace evermap::sim::render {

// Faces in primID order: +x, -x, +y, -y, +z (top), -z (bottom) of the box's
// own axes.
enum FaceIndex : int { kFacePosX = 0, kFaceNegX, kFacePosY, kFaceNegY, kFaceTop, kFaceBottom };

// Surface coordinates of a point on a face: (u, v) in metres from the face's
// lower-left corner as seen from outside the box (v up for side faces), and
// the face's extent.
struct FaceCoords {
  float u = 0.0f;
  float v = 0.0f;
  float width = 0.0f;
  float height = 0.0f;
  int face = 0;
};

// A box reduced to what the per-hit code needs, in float.
struct BoxFrame {
  Eigen::Vector3f centre;
  Eigen::Vector3f half;
  float cos_yaw = 1.0f;
  float sin_yaw = 0.0f;

  explicit BoxFrame(const Box& box)
      : centre(box.centre.cast<float>()),
        half(box.half_size.cast<float>()),
        cos_yaw(static_cast<float>(std::cos(box.yaw))),
        sin_yaw(static_cast<float>(std::sin(box.yaw))) {}

  // World-frame outward unit normal of a face.
  Eigen::Vector3f Normal(int face) const {
    switch (face) {
      case kFacePosX: return {cos_yaw, sin_yaw, 0.0f};
      case kFaceNegX: return {-cos_yaw, -sin_yaw, 0.0f};
      case kFacePosY: return {-sin_yaw, cos_yaw, 0.0f};
      case kFaceNegY: return {sin_yaw, -cos_yaw, 0.0f};
      case kFaceTop: return {0.0f, 0.0f, 1.0f};
      default: return {0.0f, 0.0f, -1.0f};
    }
  }

  // Face coordinates (u, v) of n world points (x, y, z) on one face, with
  // the same arithmetic as Coords() (so the same bits); the extent and face
  // go to `extent`. A separate loop per face so each vectorises.
  template <int kN>
  void CoordsN(const float* x, const float* y, const float* z, int face, float* u, float* v,
               FaceCoords* extent) const {
    float qx[kN], qy[kN], qz[kN];
    for (int k = 0; k < kN; ++k) {
      const float dx = x[k] - centre.x();
      const float dy = y[k] - centre.y();
      qx[k] = cos_yaw * dx + sin_yaw * dy;
      qy[k] = -sin_yaw * dx + cos_yaw * dy;
      qz[k] = z[k] - centre.z();
    }
    const float hx = half.x(), hy = half.y(), hz = half.z();
    *extent = Coords(centre, face);  // width, height, face (u, v unused)
    switch (face) {
      case kFacePosX: for (int k = 0; k < kN; ++k) { u[k] = hy - qy[k]; v[k] = qz[k] + hz; } break;
      case kFaceNegX: for (int k = 0; k < kN; ++k) { u[k] = qy[k] + hy; v[k] = qz[k] + hz; } break;
      case kFacePosY: for (int k = 0; k < kN; ++k) { u[k] = qx[k] + hx; v[k] = qz[k] + hz; } break;
      case kFaceNegY: for (int k = 0; k < kN; ++k) { u[k] = hx - qx[k]; v[k] = qz[k] + hz; } break;
      case kFaceTop: for (int k = 0; k < kN; ++k) { u[k] = qx[k] + hx; v[k] = qy[k] + hy; } break;
      default: for (int k = 0; k < kN; ++k) { u[k] = qx[k] + hx; v[k] = hy - qy[k]; } break;
    }
  }

  // Surface coordinates of world point p (assumed on `face`).
  FaceCoords Coords(const Eigen::Vector3f& p, int face) const {
    const float dx = p.x() - centre.x();
    const float dy = p.y() - centre.y();
    const float qx = cos_yaw * dx + sin_yaw * dy;   // box-local x
    const float qy = -sin_yaw * dx + cos_yaw * dy;  // box-local y
    const float qz = p.z() - centre.z();
    FaceCoords c;
    c.face = face;
    switch (face) {
      case kFacePosX: c.u = half.y() - qy; c.v = qz + half.z(); c.width = 2 * half.y(); c.height = 2 * half.z(); break;
      case kFaceNegX: c.u = qy + half.y(); c.v = qz + half.z(); c.width = 2 * half.y(); c.height = 2 * half.z(); break;
      case kFacePosY: c.u = qx + half.x(); c.v = qz + half.z(); c.width = 2 * half.x(); c.height = 2 * half.z(); break;
      case kFaceNegY: c.u = half.x() - qx; c.v = qz + half.z(); c.width = 2 * half.x(); c.height = 2 * half.z(); break;
      case kFaceTop: c.u = qx + half.x(); c.v = qy + half.y(); c.width = 2 * half.x(); c.height = 2 * half.y(); break;
      default: c.u = qx + half.x(); c.v = half.y() - qy; c.width = 2 * half.x(); c.height = 2 * half.y(); break;
    }
    return c;
  }
};

// World point of face coordinates (u, v) on `face` (inverse of Coords).
inline Eigen::Vector3f FacePoint(const BoxFrame& b, int face, float u, float v) {
  const Eigen::Vector3f& h = b.half;
  float qx = 0, qy = 0, qz = v - h.z();
  switch (face) {
    case kFacePosX: qx = h.x(); qy = h.y() - u; break;
    case kFaceNegX: qx = -h.x(); qy = u - h.y(); break;
    case kFacePosY: qx = u - h.x(); qy = h.y(); break;
    case kFaceNegY: qx = h.x() - u; qy = -h.y(); break;
    case kFaceTop: qx = u - h.x(); qy = v - h.y(); qz = h.z(); break;
    default: qx = u - h.x(); qy = h.y() - v; qz = -h.z(); break;
  }
  return {b.centre.x() + b.cos_yaw * qx - b.sin_yaw * qy, b.centre.y() + b.sin_yaw * qx + b.cos_yaw * qy,
          b.centre.z() + qz};
}

// The 8 world-frame corners of a box; corner index bits: 1 = +x, 2 = +y, 4 = +z.
inline std::array<Eigen::Vector3d, 8> BoxCorners(const Box& box) {
  const double c = std::cos(box.yaw);
  const double s = std::sin(box.yaw);
  std::array<Eigen::Vector3d, 8> out;
  for (int i = 0; i < 8; ++i) {
    const double lx = (i & 1) ? box.half_size.x() : -box.half_size.x();
    const double ly = (i & 2) ? box.half_size.y() : -box.half_size.y();
    const double lz = (i & 4) ? box.half_size.z() : -box.half_size.z();
    out[static_cast<std::size_t>(i)] = box.centre + Eigen::Vector3d(c * lx - s * ly, s * lx + c * ly, lz);
  }
  return out;
}

// Corner indices of each face (FaceIndex order), in order around the face
// (winding is irrelevant: no back-face culling).
inline constexpr std::array<std::array<int, 4>, 6> kFaceCorners = {{
    {1, 3, 7, 5},  // +x
    {0, 4, 6, 2},  // -x
    {2, 6, 7, 3},  // +y
    {0, 1, 5, 4},  // -y
    {4, 5, 7, 6},  // top
    {0, 2, 3, 1},  // bottom
}};

}  // namespace evermap::sim::render
