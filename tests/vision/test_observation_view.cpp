#include "evermap/vision/observation_view.h"

#include <gtest/gtest.h>

#include <mrpt/img/CImage.h>
#include <mrpt/obs/CObservationImage.h>
#include <opencv2/core.hpp>

#include "evermap/core/error.h"
#include "panorama_fixtures.h"

namespace evermap::vision {
namespace {

const EquirectCamera kCamera =
    EquirectCamera::SquarePixels(testing::kPanoWidth, testing::kPanoHeight);

TEST(ObservationView, SameViewAsFromTheImage) {
  const cv::Mat pano = testing::PanoramaA();
  cv::Mat bgr;
  cv::merge(std::vector<cv::Mat>{pano, pano, pano}, bgr);
  FeatureExtractor extractor{FeatureOptions{}};
  const SphericalView direct = extractor.Extract(testing::View(pano), kCamera);
  ASSERT_GT(direct.size(), 500u);
  for (const cv::Mat* m : {&pano, static_cast<const cv::Mat*>(&bgr)}) {
    mrpt::obs::CObservationImage obs;
    obs.sensorLabel = "PANO";
    obs.image = mrpt::img::CImage(*m, mrpt::img::DEEP_COPY);
    EXPECT_TRUE(ViewFromObservation(obs, kCamera, extractor) == direct);
  }
}

TEST(ObservationView, BadImagesAreDataErrors) {
  FeatureExtractor extractor{FeatureOptions{}};
  mrpt::obs::CObservationImage obs;
  obs.sensorLabel = "PANO";
  obs.image = mrpt::img::CImage(cv::Mat(100, 200, CV_8UC1, cv::Scalar(0)), mrpt::img::DEEP_COPY);
  try {
    ViewFromObservation(obs, kCamera, extractor);
    ADD_FAILURE() << "wrong size accepted";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("\"PANO\""), std::string::npos) << e.what();
  }
  mrpt::obs::CObservationImage external;
  external.sensorLabel = "PANO";
  external.image.setExternalStorage("/nonexistent/evermap_missing_image.png");
  EXPECT_THROW(ViewFromObservation(external, kCamera, extractor), DataError);
  mrpt::obs::CObservationImage empty;
  EXPECT_THROW(ViewFromObservation(empty, kCamera, extractor), DataError);
}

}  // namespace
}  // namespace evermap::vision
