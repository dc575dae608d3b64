// The simulated world as an MRPT .3Dscene (see world_export.h).
#include <mrpt/opengl/CBox.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CSetOfLines.h>
#include <mrpt/opengl/CText.h>

#include "evermap/core/atomic_file.h"
#include "evermap/export/world_export.h"
#include "scene_encoding.h"
#include "world_box.h"

namespace evermap::exporting {

std::vector<uint8_t> EncodeWorldScene(const sim::World& world, const sim::Scene& scene) {
  mrpt::opengl::COpenGLScene gl;
  for (const sim::Box& box : scene.boxes) {
    if (IsCeiling(box)) continue;
    const Eigen::Vector3d& h = box.half_size;
    auto obj = mrpt::opengl::CBox::Create(mrpt::math::TPoint3D(-h.x(), -h.y(), -h.z()),
                                          mrpt::math::TPoint3D(h.x(), h.y(), h.z()));
    obj->setPose(mrpt::poses::CPose3D(box.centre.x(), box.centre.y(), box.centre.z(), box.yaw, 0, 0));
    obj->setColor_u8(ToByte(box.material.albedo.x()), ToByte(box.material.albedo.y()),
                     ToByte(box.material.albedo.z()));
    obj->setName(world.ObjectName(box.object_id));
    gl.insert(obj);
  }
  auto route = mrpt::opengl::CSetOfLines::Create();
  route->setColor_u8(230, 30, 30);
  route->setLineWidth(3.0f);
  const auto& nodes = world.route();
  for (size_t i = 0; i < nodes.size(); ++i) {
    const auto& a = nodes[i].xy;
    const auto& b = nodes[(i + 1) % nodes.size()].xy;
    route->appendLine(a.x(), a.y(), 0.02, b.x(), b.y(), 0.02);
  }
  gl.insert(route);
  for (const sim::Place& place : world.places()) {
    // A small cube (MRPT 2.5's CSphere is misaligned under make_shared: UBSan).
    auto marker = mrpt::opengl::CBox::Create(mrpt::math::TPoint3D(-0.12, -0.12, 0.0),
                                             mrpt::math::TPoint3D(0.12, 0.12, 0.24));
    marker->setLocation(place.xy.x(), place.xy.y(), 0.0);
    marker->setColor_u8(30, 90, 230);
    gl.insert(marker);
    auto label = mrpt::opengl::CText::Create(place.name);
    label->setLocation(place.xy.x(), place.xy.y(), 0.5);
    gl.insert(label);
  }
  return EncodeScene(gl);
}

void WriteWorldScene(const sim::World& world, const sim::Scene& scene, const std::string& path) {
  WriteFileAtomically(path, EncodeWorldScene(world, scene));
}

}  // namespace evermap::exporting
