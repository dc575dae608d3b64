// The predicted place map as an MRPT .3Dscene (see temporal_export.h).
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CPointCloudColoured.h>
#include <mrpt/opengl/stock_objects.h>

#include <algorithm>

#include "evermap/core/atomic_file.h"
#include "evermap/core/error.h"
#include "evermap/export/temporal_export.h"
#include "scene_encoding.h"

namespace evermap::exporting {

std::vector<uint8_t> EncodePlaceScene(const temporal::PlaceMap& place, std::span<const float> p) {
  if (p.size() != place.cell_count()) throw UsageError("EncodePlaceScene: prediction size mismatch");
  auto cloud = mrpt::opengl::CPointCloudColoured::Create();
  cloud->setPointSize(static_cast<float>(std::clamp(place.resolution_m() * 40.0, 2.0, 12.0)));
  place.ForEachCell([&](const temporal::CellView& cell) {
    if (cell.index >= p.size() || p[cell.index] < 0.5f) return;
    const Eigen::Vector3f& q = cell.centre_m;
    const float h = std::clamp(q.z() / 2.5f, 0.0f, 1.0f);
    cloud->push_back(q.x(), q.y(), q.z(), h, 0.3f + 0.4f * (1 - h), 1.0f - h);
  });
  mrpt::opengl::COpenGLScene scene;
  scene.insert(cloud);
  scene.insert(mrpt::opengl::stock_objects::CornerXYZSimple(0.5f, 2.0f));
  return EncodeScene(scene);
}

void WritePlaceScene(const temporal::PlaceMap& place, std::span<const float> p, const std::string& path) {
  WriteFileAtomically(path, EncodePlaceScene(place, p));
}

}  // namespace evermap::exporting
