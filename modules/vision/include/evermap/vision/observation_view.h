// The MRPT edge of the vision module: a SphericalView from a panorama stored
// as mrpt::obs::CObservationImage (architecture.md: rawlog panoramas are
// CObservationImage, their equirectangular model comes from the INI/README).
// Only this header's .cpp includes MRPT's image and observation headers.
#pragma once

#include "evermap/vision/equirect_camera.h"
#include "evermap/vision/features.h"
#include "evermap/vision/spherical_view.h"

namespace mrpt::obs {
class CObservationImage;
}

namespace evermap::vision {

// Extracts the features of `observation.image` (grey or colour; an
// externally stored image is loaded first). DataError naming the
// observation's sensor label when the image cannot be loaded, is empty, is
// not 8-bit, or does not have the camera's size.
SphericalView ViewFromObservation(const mrpt::obs::CObservationImage& observation,
                                  const EquirectCamera& camera, FeatureExtractor& extractor);

}  // namespace evermap::vision
