// The one place an MRPT opengl scene becomes bytes: the serialised
// mrpt::opengl::COpenGLScene that SceneViewer3D opens as a `.3Dscene` file.
// Internal to the export module; every scene export goes through it.
#pragma once

#include <cstdint>
#include <vector>

namespace mrpt::opengl {
class COpenGLScene;
}

namespace evermap::exporting {

// The scene serialised with mrpt::serialization (CArchive << scene).
std::vector<uint8_t> EncodeScene(const mrpt::opengl::COpenGLScene& scene);

}  // namespace evermap::exporting
