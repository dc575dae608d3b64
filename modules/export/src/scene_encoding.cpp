#include "scene_encoding.h"

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/serialization/CArchive.h>

namespace evermap::exporting {

std::vector<uint8_t> EncodeScene(const mrpt::opengl::COpenGLScene& scene) {
  mrpt::io::CMemoryStream stream;
  auto archive = mrpt::serialization::archiveFrom(stream);
  archive << scene;
  const auto* data = static_cast<const uint8_t*>(stream.getRawBufferData());
  return {data, data + stream.getTotalBytesCount()};
}

}  // namespace evermap::exporting
