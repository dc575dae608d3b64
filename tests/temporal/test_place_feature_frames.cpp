// The adapter from observations to spectral feature places
// (place_feature_frames.h) and the place images of `.evpl` files:
//  - which observations become image frames, with which intrinsics and
//    pixels (RGB-D intensity image; a CObservationImage only by label);
//  - frames are assigned to the nearest place within place_radius_m of the
//    odometry, others skipped; the last image of each place is kept;
//  - images round trip through the file, files without images and the
//    image-unaware reader still load, and a damaged image chunk is a
//    DataError naming the file.
#include <gtest/gtest.h>

#include <mrpt/img/CImage.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/obs/CObservationImage.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <random>
#include <string>

#include "evermap/core/container.h"
#include "evermap/core/error.h"
#include "evermap/temporal/feature_place_file.h"
#include "evermap/temporal/place_feature_frames.h"
#include "test_files.h"

namespace evermap::temporal {
namespace {

// A textured BGR image: random filled rectangles and circles (seeded), so
// ORB finds a few hundred corners.
cv::Mat Texture(uint64_t seed, int width = 320, int height = 240) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> x(0, width - 1), y(0, height - 1), c(0, 255), r(3, 25);
  cv::Mat m(height, width, CV_8UC3, cv::Scalar(128, 128, 128));
  for (int i = 0; i < 150; ++i) {
    const cv::Scalar colour(c(rng), c(rng), c(rng));
    if (i % 2 == 0) {
      const cv::Point a(x(rng), y(rng));
      cv::rectangle(m, a, a + cv::Point(r(rng), r(rng)), colour, cv::FILLED);
    } else {
      cv::circle(m, cv::Point(x(rng), y(rng)), r(rng), colour, cv::FILLED);
    }
  }
  return m;
}

mrpt::img::TCamera Intrinsics(int width, int height) {
  mrpt::img::TCamera cam;
  cam.ncols = static_cast<uint32_t>(width);
  cam.nrows = static_cast<uint32_t>(height);
  cam.fx(280.0);
  cam.fy(281.0);
  cam.cx(159.0);
  cam.cy(118.0);
  return cam;
}

Ticks T(int minutes) { return kUnixEpochTicks + (int64_t{1800000000} + 60LL * minutes) * kTicksPerSecond; }

mrpt::obs::CObservation3DRangeScan Rgbd(const cv::Mat& image, int minutes, bool with_image = true) {
  mrpt::obs::CObservation3DRangeScan o;
  o.sensorLabel = "RGBD";
  o.timestamp = mrpt::Clock::time_point(mrpt::Clock::duration(T(minutes)));
  o.cameraParamsIntensity = Intrinsics(image.cols, image.rows);
  o.hasIntensityImage = with_image;
  if (with_image) o.intensityImage = mrpt::img::CImage(image, mrpt::img::DEEP_COPY);
  return o;
}

TEST(ImageFrames, TheRgbdIntensityImageWithItsIntrinsics) {
  const cv::Mat image = Texture(1);
  const auto frame = ImageFrameOf(Rgbd(image, 0), Pose2D{1, 2, 0.5}, {});
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->sensor_label, "RGBD");
  EXPECT_EQ(frame->stamp(), T(0));
  ASSERT_TRUE(frame->odometry);
  EXPECT_DOUBLE_EQ(frame->odometry->y, 2.0);
  const PlaceImage& pi = frame->image;
  EXPECT_FALSE(pi.Check().has_value());
  EXPECT_EQ(pi.camera.width, 320);
  EXPECT_EQ(pi.camera.height, 240);
  EXPECT_DOUBLE_EQ(pi.camera.fx, 280.0);
  EXPECT_DOUBLE_EQ(pi.camera.fy, 281.0);
  EXPECT_DOUBLE_EQ(pi.camera.cx, 159.0);
  EXPECT_DOUBLE_EQ(pi.camera.cy, 118.0);
  ASSERT_EQ(pi.channels, 3);
  // Pixels packed row by row, BGR as the observation holds them.
  for (const cv::Point p : {cv::Point(0, 0), cv::Point(319, 239), cv::Point(17, 101)}) {
    const cv::Vec3b v = image.at<cv::Vec3b>(p);
    const size_t at = (static_cast<size_t>(p.y) * 320 + static_cast<size_t>(p.x)) * 3;
    EXPECT_EQ(pi.pixels[at], v[0]);
    EXPECT_EQ(pi.pixels[at + 1], v[1]);
    EXPECT_EQ(pi.pixels[at + 2], v[2]);
  }
}

TEST(ImageFrames, OnlyImageObservationsAndTheChosenSensor) {
  const cv::Mat image = Texture(2);
  EXPECT_FALSE(ImageFrameOf(Rgbd(image, 0, false), std::nullopt, {}));  // depth only
  ImageFrameOptions other;
  other.sensor = "KINECT";
  EXPECT_FALSE(ImageFrameOf(Rgbd(image, 0), std::nullopt, other));

  mrpt::obs::CObservationImage cam;
  cam.sensorLabel = "CAMERA";
  cam.timestamp = mrpt::Clock::time_point(mrpt::Clock::duration(T(3)));
  cam.image = mrpt::img::CImage(image, mrpt::img::DEEP_COPY);
  cam.cameraParams = Intrinsics(image.cols, image.rows);
  EXPECT_FALSE(ImageFrameOf(cam, std::nullopt, {}));  // not by default: it might be a panorama
  ImageFrameOptions by_label;
  by_label.image_label = "CAMERA";
  const auto frame = ImageFrameOf(cam, std::nullopt, by_label);
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->stamp(), T(3));
  EXPECT_DOUBLE_EQ(frame->image.camera.fy, 281.0);
  by_label.image_label = "PANO";
  EXPECT_FALSE(ImageFrameOf(cam, std::nullopt, by_label));
}

TEST(ImageFrames, AnImageThatDisagreesWithItsIntrinsicsIsADataErrorNamingTheSensor) {
  auto o = Rgbd(Texture(3), 0);
  o.cameraParamsIntensity = Intrinsics(640, 480);
  try {
    ImageFrameOf(o, std::nullopt, {});
    FAIL() << "expected a DataError";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("\"RGBD\""), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("640 x 480"), std::string::npos) << e.what();
  }
  auto bad = Rgbd(Texture(3), 0);
  bad.cameraParamsIntensity.fx(0.0);
  EXPECT_THROW(ImageFrameOf(bad, std::nullopt, {}), DataError);
}

TEST(ImageFrames, TheNearestPlaceWithinTheRadius) {
  const std::vector<PlaceDef> places = {{"a", {0, 0, 0}}, {"b", {2, 0, 0}}, {"c", {10, 10, 0}}};
  EXPECT_EQ(NearestPlaceWithin(places, {0.3, 0.1, 2.0}, 1.5), 0);
  EXPECT_EQ(NearestPlaceWithin(places, {1.2, 0, 0}, 1.5), 1);
  EXPECT_EQ(NearestPlaceWithin(places, {1.0, 0, 0}, 1.5), 1);  // a tie: the later, as TemporalMapBuilder
  EXPECT_EQ(NearestPlaceWithin(places, {5, 5, 0}, 1.5), -1);
  EXPECT_EQ(NearestPlaceWithin(places, {10, 11.4, 0}, 1.5), 2);
  EXPECT_EQ(NearestPlaceWithin(places, {10, 11.6, 0}, 1.5), -1);
}

TEST(FeaturePlaceBuilder, AssignsByOdometryKeepsTheLastImageAndFits) {
  const std::vector<PlaceDef> places = {{"kitchen", {0, 0, 0}}, {"sofa", {5, 0, 0}}};
  FeaturePlaceBuilder builder(places, FeaturePlaceConfig{}, ImageFrameOptions{});
  const cv::Mat kitchen = Texture(10), sofa = Texture(11);
  auto add = [&](const cv::Mat& image, int minutes, std::optional<Pose2D> odometry) {
    const auto frame = ImageFrameOf(Rgbd(image, minutes), odometry, {});
    return builder.Add(*frame);
  };
  int minute = 0;
  for (int visit = 0; visit < 6; ++visit) {
    const ImageFrameOutcome k = add(kitchen, minute++, Pose2D{0.1, -0.1, 0.02});
    EXPECT_EQ(k.place, 0);
    EXPECT_GT(k.summary.features, 100u);
    if (visit > 0) {
      EXPECT_GT(k.summary.verified, k.summary.features / 2) << "the same image again";
    }
    EXPECT_EQ(add(sofa, minute++, Pose2D{5.2, 0.3, 0}).place, 1);
  }
  EXPECT_EQ(add(kitchen, minute++, std::nullopt).place, -1);            // no odometry
  EXPECT_EQ(add(kitchen, minute++, Pose2D{2.5, 0, 0}).place, -1);       // between places
  const cv::Mat last = Texture(12);
  EXPECT_EQ(add(last, minute++, Pose2D{4.5, 0.5, 0}).place, 1);
  EXPECT_EQ(builder.map().place(0).observation_count(), 6u);
  EXPECT_EQ(builder.map().place(1).observation_count(), 7u);

  const FeaturePlaceFile file = builder.Finish();
  EXPECT_TRUE(file.map.fitted());
  ASSERT_EQ(file.images.size(), 2u);
  const PlaceImage* image = file.ImageOf("sofa");
  ASSERT_NE(image, nullptr);
  EXPECT_EQ(image->stamp, T(minute - 1));
  EXPECT_EQ(image->pixels[0], last.at<cv::Vec3b>(0, 0)[0]);
  EXPECT_EQ(file.ImageOf("kitchen")->stamp, T(10));
}

// A fitted two-place map with an image of one place, via the builder.
FeaturePlaceFile SmallFile() {
  FeaturePlaceBuilder builder({{"kitchen", {0, 0, 0}}, {"sofa", {5, 0, 0}}}, FeaturePlaceConfig{},
                              ImageFrameOptions{});
  for (int i = 0; i < 3; ++i) builder.Add(*ImageFrameOf(Rgbd(Texture(20), i), Pose2D{0, 0, 0}, {}));
  return builder.Finish();
}

TEST(FeaturePlaceFileImages, RoundTripAndTheImageUnawareReaderStillLoads) {
  const FeaturePlaceFile file = SmallFile();
  ASSERT_EQ(file.images.size(), 1u);
  const std::vector<uint8_t> bytes = SerializeFeaturePlaceFile(file.map, file.images);
  const FeaturePlaceFile back = ParseFeaturePlaceFile(bytes, "x.evpl");
  ASSERT_EQ(back.images.size(), 1u);
  EXPECT_EQ(back.images[0].place, "kitchen");
  EXPECT_EQ(back.images[0].stamp, file.images[0].stamp);
  EXPECT_EQ(back.images[0].camera, file.images[0].camera);
  EXPECT_EQ(back.images[0].pixels, file.images[0].pixels);
  EXPECT_EQ(back.map.place(0).feature_count(), file.map.place(0).feature_count());
  // The reader of maps only skips the images; a file without images loads
  // with none.
  EXPECT_EQ(ParseFeaturePlaceMap(bytes, "x.evpl").place(0).feature_count(), file.map.place(0).feature_count());
  EXPECT_TRUE(ParseFeaturePlaceFile(SerializeFeaturePlaceMap(file.map), "old.evpl").images.empty());
}

TEST(FeaturePlaceFileImages, InvalidImagesAreRefusedOnSave) {
  const FeaturePlaceFile file = SmallFile();
  auto images = file.images;
  images[0].place = "nowhere";
  EXPECT_THROW(SerializeFeaturePlaceFile(file.map, images), UsageError);
  images = {file.images[0], file.images[0]};
  EXPECT_THROW(SerializeFeaturePlaceFile(file.map, images), UsageError);
  images = file.images;
  images[0].pixels.pop_back();
  EXPECT_THROW(SerializeFeaturePlaceFile(file.map, images), UsageError);
}

// A file whose IMAG chunk holds `payload` (checksums recomputed), to test
// the content checks rather than the CRC.
std::vector<uint8_t> WithImageChunk(const FeaturePlaceFile& file, std::vector<uint8_t> payload) {
  const Container c = Container::Parse(SerializeFeaturePlaceFile(file.map, file.images), "x", FourCC("EVPL"),
                                       kFeaturePlaceFileVersion);
  ContainerWriter out(FourCC("EVPL"), kFeaturePlaceFileVersion);
  for (const ContainerChunk& chunk : c.chunks()) {
    out.Add(chunk.tag, chunk.tag == FourCC("IMAG") ? std::span<const uint8_t>(payload) : chunk.payload);
  }
  return out.Serialize();
}

std::vector<uint8_t> ImagePayload(const PlaceImage& image) {
  ByteWriter w;
  WritePlaceImage(w, image);
  return w.Take();
}

void ExpectDataErrorNaming(const std::vector<uint8_t>& bytes, const std::string& needle) {
  try {
    ParseFeaturePlaceFile(bytes, "damaged.evpl");
    FAIL() << "expected a DataError mentioning " << needle;
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("damaged.evpl"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(FeaturePlaceFileImages, EveryDamagedImageIsADataErrorNamingTheFile) {
  const FeaturePlaceFile file = SmallFile();
  const PlaceImage good = file.images[0];
  // Flipped bytes inside the image chunk: the CRC.
  std::vector<uint8_t> bytes = SerializeFeaturePlaceFile(file.map, file.images);
  std::mt19937_64 rng(7);
  const size_t image_bytes = ImagePayload(good).size();
  std::uniform_int_distribution<size_t> in_image(bytes.size() - 24 - 4 - image_bytes, bytes.size() - 24 - 5);
  for (int i = 0; i < 5; ++i) {
    std::vector<uint8_t> flipped = bytes;
    flipped[in_image(rng)] ^= 0x10;
    EXPECT_THROW(ParseFeaturePlaceFile(flipped, "damaged.evpl"), DataError);
  }
  // Truncated.
  bytes.resize(bytes.size() - image_bytes / 2);
  EXPECT_THROW(ParseFeaturePlaceFile(bytes, "damaged.evpl"), DataError);
  // Consistent checksums, inconsistent content.
  PlaceImage unknown = good;
  unknown.place = "attic";
  ExpectDataErrorNaming(WithImageChunk(file, ImagePayload(unknown)), "attic");
  std::vector<uint8_t> short_pixels = ImagePayload(good);
  short_pixels.pop_back();
  ExpectDataErrorNaming(WithImageChunk(file, short_pixels), "damaged.evpl");
  std::vector<uint8_t> extra = ImagePayload(good);
  extra.push_back(0);
  ExpectDataErrorNaming(WithImageChunk(file, extra), "damaged.evpl");
  PlaceImage grey2 = good;
  grey2.channels = 2;
  ExpectDataErrorNaming(WithImageChunk(file, ImagePayload(grey2)), "channels");
  PlaceImage huge = good;
  huge.camera.width = 100000;
  ExpectDataErrorNaming(WithImageChunk(file, ImagePayload(huge)), "out of range");
  PlaceImage no_focal = good;
  no_focal.camera.fx = 0;
  ExpectDataErrorNaming(WithImageChunk(file, ImagePayload(no_focal)), "intrinsics");
  // Two images of one place.
  ContainerWriter two(FourCC("EVPL"), kFeaturePlaceFileVersion);
  const Container c = Container::Parse(SerializeFeaturePlaceFile(file.map, file.images), "x", FourCC("EVPL"),
                                       kFeaturePlaceFileVersion);
  for (const ContainerChunk& chunk : c.chunks()) {
    two.Add(chunk.tag, chunk.payload);
    if (chunk.tag == FourCC("IMAG")) two.Add(chunk.tag, chunk.payload);
  }
  ExpectDataErrorNaming(two.Serialize(), "second image");
}

}  // namespace
}  // namespace evermap::temporal
