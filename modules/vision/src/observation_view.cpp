#include "evermap/vision/observation_view.h"

#include <exception>
#include <string>

#include <mrpt/img/CImage.h>
#include <mrpt/obs/CObservationImage.h>
#include <opencv2/core.hpp>

#include "evermap/core/error.h"
#include "evermap/vision/image_view.h"

namespace evermap::vision {

SphericalView ViewFromObservation(const mrpt::obs::CObservationImage& observation,
                                  const EquirectCamera& camera, FeatureExtractor& extractor) {
  const std::string where = "CObservationImage \"" + observation.sensorLabel + "\"";
  cv::Mat image;
  try {
    observation.image.forceLoad();  // no-op unless externally stored
    image = observation.image.asCvMatRef();
  } catch (const std::exception& e) {
    throw DataError(where + ": cannot load the image: " + e.what());
  }
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) {
    throw DataError(where + ": expected a non-empty 8-bit grey or colour image, got " +
                    std::to_string(image.cols) + " x " + std::to_string(image.rows) + " with " +
                    std::to_string(image.channels()) + " channels of depth " +
                    std::to_string(image.depth()));
  }
  if (!image.isContinuous() && image.step[0] == 0) image = image.clone();
  const ImageView view{image.data, image.cols, image.rows, image.channels(), image.step[0]};
  try {
    return extractor.Extract(view, camera);
  } catch (const DataError& e) {
    throw DataError(where + ": " + e.what());
  }
}

}  // namespace evermap::vision
