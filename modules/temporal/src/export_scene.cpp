// The MRPT part of the exports (kept in its own file: MRPT headers are slow).
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CPointCloudColoured.h>
#include <mrpt/opengl/stock_objects.h>
#include <mrpt/serialization/CArchive.h>

#include <algorithm>

#include "evermap/core/atomic_file.h"
#include "evermap/core/error.h"
#include "evermap/temporal/exports.h"

namespace evermap::temporal {

void Write3DScene(const PlaceMap& place, std::span<const float> p, const std::string& path) {
  if (p.size() != place.cell_count()) throw UsageError("Write3DScene: prediction size mismatch");
  auto cloud = mrpt::opengl::CPointCloudColoured::Create();
  cloud->setPointSize(static_cast<float>(std::clamp(place.tree().getResolution() * 40.0, 2.0, 12.0)));
  for (auto it = place.tree().begin_leafs(), end = place.tree().end_leafs(); it != end; ++it) {
    const uint32_t c = it->cell();
    if (c >= p.size() || p[c] < 0.5f) continue;
    const octomap::point3d q = it.getCoordinate();
    const float h = std::clamp(q.z() / 2.5f, 0.0f, 1.0f);
    cloud->push_back(q.x(), q.y(), q.z(), h, 0.3f + 0.4f * (1 - h), 1.0f - h);
  }
  mrpt::opengl::COpenGLScene scene;
  scene.insert(cloud);
  scene.insert(mrpt::opengl::stock_objects::CornerXYZSimple(0.5f, 2.0f));
  mrpt::io::CMemoryStream mem;
  auto archive = mrpt::serialization::archiveFrom(mem);
  archive << scene;
  const auto* bytes = static_cast<const uint8_t*>(mem.getRawBufferData());
  WriteFileAtomically(path, std::span<const uint8_t>(bytes, mem.getTotalBytesCount()));
}

}  // namespace evermap::temporal
