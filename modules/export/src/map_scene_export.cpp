// The map as an MRPT .3Dscene (see map_export.h).
#include <mrpt/opengl/CBox.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CPointCloudColoured.h>
#include <mrpt/opengl/CSetOfLines.h>
#include <mrpt/opengl/CText.h>

#include <algorithm>
#include <cmath>

#include "evermap/core/atomic_file.h"
#include "evermap/core/options.h"
#include "evermap/export/map_export.h"
#include "scene_encoding.h"

namespace evermap::exporting {
namespace {

struct Rgb {
  float r, g, b;
};

// Brightness falls linearly from 1 at S1 to 0.3 at the last stage.
float StageBrightness(int stage, int stages) {
  if (stages <= 1) return 1.0f;
  return 1.0f - 0.7f * static_cast<float>(stage - 1) / static_cast<float>(stages - 1);
}

Rgb StageColour(const memory::FeatureState& s, const memory::MemoryOptions& o) {
  if (s.store == memory::Store::kLongTerm) {
    const float k = StageBrightness(s.stage, o.ltm_stages);
    return {0.15f * k, 1.0f * k, 0.25f * k};
  }
  const float k = StageBrightness(s.stage, o.stm_stages);
  return {1.0f * k, 0.55f * k, 0.05f * k};
}

}  // namespace

size_t SceneObjectCount(const map::HybridMap& map) { return 2 + 3 * map.nodes.size(); }

std::vector<uint8_t> EncodeMapScene(const map::HybridMap& map, const SceneExportOptions& options) {
  config::ThrowIfInvalid(options, "scene export options");
  mrpt::opengl::COpenGLScene scene;

  auto odometry = mrpt::opengl::CSetOfLines::Create();
  odometry->setName("odometry edges");
  odometry->setColor_u8(120, 120, 120);
  odometry->setLineWidth(2.0f);
  auto visual = mrpt::opengl::CSetOfLines::Create();
  visual->setName("visual edges");
  visual->setColor_u8(40, 90, 230);
  visual->setLineWidth(1.5f);
  for (const map::GraphEdge& e : map.graph.edges) {
    const evermap::Pose2D& a = map.graph.poses.at(e.from);
    const evermap::Pose2D& b = map.graph.poses.at(e.to);
    auto& lines = e.kind == map::EdgeKind::kVisual ? visual : odometry;
    const double z = e.kind == map::EdgeKind::kVisual ? 0.05 : 0.02;
    lines->appendLine(a.x, a.y, z, b.x, b.y, z);
  }
  scene.insert(odometry);
  scene.insert(visual);

  const double h = options.node_size_m / 2;
  for (const auto& [id, node] : map.nodes) {
    const evermap::Pose2D& pose = map.graph.poses.at(id);
    auto box = mrpt::opengl::CBox::Create(mrpt::math::TPoint3D(-h, -h, 0.0), mrpt::math::TPoint3D(h, h, 2 * h));
    box->setPose(mrpt::poses::CPose3D(pose.x, pose.y, 0.0, pose.yaw, 0, 0));
    box->setColor_u8(220, 40, 40);
    box->setName("node " + std::to_string(id));
    scene.insert(box);

    auto label = mrpt::opengl::CText::Create("n" + std::to_string(id));
    label->setLocation(pose.x, pose.y, options.camera_height_m + options.sphere_radius_m + 0.15);
    scene.insert(label);

    // Features: bearing (camera frame) rotated by the node's yaw.
    auto cloud = mrpt::opengl::CPointCloudColoured::Create();
    cloud->setName("features " + std::to_string(id));
    cloud->setPointSize(options.point_size_px);
    const double c = std::cos(pose.yaw);
    const double s = std::sin(pose.yaw);
    const auto& features = node.adaptive.features();
    const auto& ids = node.adaptive.ids();
    const auto& memory = node.adaptive.memory();
    for (size_t i = 0; i < features.size(); ++i) {
      const auto state = memory.Find(ids[i]);
      if (!state || (state->store == memory::Store::kShortTerm && !options.include_stm)) continue;
      const Eigen::Vector3d& b = features.bearings()[i];
      const double r = options.sphere_radius_m;
      const Rgb colour = StageColour(*state, map.memory_options);
      cloud->push_back(static_cast<float>(pose.x + r * (c * b.x() - s * b.y())),
                       static_cast<float>(pose.y + r * (s * b.x() + c * b.y())),
                       static_cast<float>(options.camera_height_m + r * b.z()), colour.r, colour.g, colour.b);
    }
    scene.insert(cloud);
  }

  return EncodeScene(scene);
}

void WriteMapScene(const map::HybridMap& map, const std::string& path, const SceneExportOptions& options) {
  WriteFileAtomically(path, EncodeMapScene(map, options));
}

}  // namespace evermap::exporting
