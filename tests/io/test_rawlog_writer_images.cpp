// RawlogWriter's options (io/rawlog_writer.h): external images stored the
// MRPT way (<stem>_Images beside the rawlog, relative names, read back
// through MRPT's own archive and CImage::setImagesPathBase), JPEG files
// equal to what MRPT embeds, gzip, and never replacing a recording.
#include <gtest/gtest.h>

#include <mrpt/img/CImage.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/obs/CObservationImage.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/serialization/CArchive.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <vector>

#include "evermap/core/error.h"
#include "evermap/io/rawlog_writer.h"
#include "test_files.h"

namespace evermap::io {
namespace {

namespace fs = std::filesystem;
using evermap::testing::TempDir;

// `s` seconds after 2027-01-15T08:00Z (UNIX time 1800000000).
mrpt::Clock::time_point At(double s) { return mrpt::Clock::fromDouble(1800000000.0 + s); }

// A colour image of seeded noise over a gradient (JPEG must really lose
// something, PNG nothing).
mrpt::img::CImage NoiseImage(int w, int h, uint32_t seed) {
  mrpt::img::CImage img(w, h, mrpt::img::CH_RGB);
  std::mt19937 rng(seed);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uint8_t* p = img(x, y);
      for (int c = 0; c < 3; ++c) p[c] = static_cast<uint8_t>((x * 3 + y * (c + 1) + rng() % 64) & 0xff);
    }
  }
  return img;
}

mrpt::obs::CObservationImage::Ptr Panorama(double t, uint32_t seed) {
  auto obs = std::make_shared<mrpt::obs::CObservationImage>();
  obs->sensorLabel = "PANO";
  obs->timestamp = At(t);
  obs->image = NoiseImage(64, 20, seed);
  return obs;
}

mrpt::obs::CObservation3DRangeScan::Ptr Rgbd(double t, uint32_t seed) {
  auto obs = std::make_shared<mrpt::obs::CObservation3DRangeScan>();
  obs->sensorLabel = "RGBD";
  obs->timestamp = At(t);
  obs->hasIntensityImage = true;
  obs->intensityImage = NoiseImage(32, 24, seed);
  obs->hasRangeImage = true;
  obs->range_is_depth = true;
  obs->rangeImage.resize(24, 32);
  obs->rangeImage.fill(1234);
  return obs;
}

std::vector<mrpt::obs::CObservation::Ptr> ReadAll(const fs::path& rawlog) {
  mrpt::io::CFileGZInputStream in(rawlog.string());
  auto archive = mrpt::serialization::archiveFrom(in);
  std::vector<mrpt::obs::CObservation::Ptr> out;
  try {
    for (;;) out.push_back(std::dynamic_pointer_cast<mrpt::obs::CObservation>(archive.ReadObject()));
  } catch (const std::exception&) {
    // end of file
  }
  return out;
}

bool SamePixels(const mrpt::img::CImage& a, const mrpt::img::CImage& b) {
  if (a.getWidth() != b.getWidth() || a.getHeight() != b.getHeight() || a.channelCount() != b.channelCount()) {
    return false;
  }
  for (size_t y = 0; y < a.getHeight(); ++y) {
    for (size_t x = 0; x < a.getWidth(); ++x) {
      for (size_t c = 0; c < static_cast<size_t>(a.channelCount()); ++c) {
        if (*a(static_cast<unsigned>(x), static_cast<unsigned>(y), static_cast<unsigned>(c)) !=
            *b(static_cast<unsigned>(x), static_cast<unsigned>(y), static_cast<unsigned>(c))) {
          return false;
        }
      }
    }
  }
  return true;
}

// Restores MRPT's process-wide settings the tests change.
class ImageSettings : public ::testing::Test {
 protected:
  void SetUp() override {
    base_ = mrpt::img::CImage::getImagesPathBase();
    quality_ = mrpt::img::CImage::SERIALIZATION_JPEG_QUALITY();
    no_jpeg_ = mrpt::img::CImage::DISABLE_JPEG_COMPRESSION();
  }
  void TearDown() override {
    mrpt::img::CImage::setImagesPathBase(base_);
    mrpt::img::CImage::SERIALIZATION_JPEG_QUALITY(quality_);
    mrpt::img::CImage::DISABLE_JPEG_COMPRESSION(no_jpeg_);
  }

 private:
  std::string base_;
  int quality_ = 0;
  bool no_jpeg_ = false;
};

using RawlogWriterImages = ImageSettings;

TEST_F(RawlogWriterImages, ExternalPngBesideTheRawlogLosslessAndCallerUntouched) {
  TempDir dir;
  const fs::path rawlog = dir / "run.rawlog";
  const auto pano = Panorama(100.25, 1);
  const auto rgbd = Rgbd(100.5, 2);
  mrpt::obs::CObservationOdometry odo;
  odo.sensorLabel = "ODOMETRY";
  odo.timestamp = At(100.0);
  RawlogWriterOptions o;
  o.images = ImageStorage::kExternal;
  RawlogWriter w(rawlog.string(), o);
  EXPECT_EQ(w.images_dir(), (dir / "run_Images").string());
  w.Write(odo);
  w.Write(*pano);
  w.Write(*rgbd);
  EXPECT_FALSE(fs::exists(dir / "run_Images"));  // only at Commit
  w.Commit();
  EXPECT_EQ(w.image_files(), 2u);
  // The caller's observations keep their pixels.
  EXPECT_FALSE(pano->image.isExternallyStored());
  EXPECT_FALSE(rgbd->intensityImage.isExternallyStored());

  const fs::path images = dir / "run_Images";
  ASSERT_TRUE(fs::is_directory(images));
  // The permissions of a folder made by mkdir (not mkdtemp's 0700).
  fs::create_directory(dir / "reference");
  EXPECT_EQ(fs::status(images).permissions(), fs::status(dir / "reference").permissions());
  fs::remove(dir / "reference");
  EXPECT_TRUE(fs::exists(images / "img_PANO_1800000100.250000000.png"));
  EXPECT_TRUE(fs::exists(images / "3DCAM_RGBD_1800000100.500000000_INT.png"));
  uint64_t bytes = 0;
  for (const auto& e : fs::directory_iterator(images)) bytes += fs::file_size(e.path());
  EXPECT_EQ(bytes, w.image_bytes());
  // Nothing else beside them (no temporary folder left).
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator{}), 2);

  const auto back = ReadAll(rawlog);
  ASSERT_EQ(back.size(), 3u);
  const auto pano_back = std::dynamic_pointer_cast<mrpt::obs::CObservationImage>(back[1]);
  const auto rgbd_back = std::dynamic_pointer_cast<mrpt::obs::CObservation3DRangeScan>(back[2]);
  ASSERT_TRUE(pano_back && rgbd_back);
  ASSERT_TRUE(pano_back->image.isExternallyStored());
  EXPECT_EQ(pano_back->image.getExternalStorageFile(), "img_PANO_1800000100.250000000.png");  // relative
  EXPECT_TRUE(rgbd_back->intensityImage.isExternallyStored());
  EXPECT_FALSE(rgbd_back->rangeImage_isExternallyStored());  // the depth stays embedded
  EXPECT_EQ(rgbd_back->rangeImage(3, 4), 1234);
  // As rawlog-edit resolves them: the path base is <stem>_Images.
  mrpt::img::CImage::setImagesPathBase(images.string());
  mrpt::img::CImage loaded;
  loaded.copyFromForceLoad(pano_back->image);
  EXPECT_TRUE(SamePixels(loaded, pano->image));
  mrpt::img::CImage intensity;
  intensity.copyFromForceLoad(rgbd_back->intensityImage);
  EXPECT_TRUE(SamePixels(intensity, rgbd->intensityImage));
}

TEST_F(RawlogWriterImages, ExternalJpegGivesThePixelsOfAnEmbeddedJpeg) {
  TempDir dir;
  const auto pano = Panorama(7.0, 3);
  mrpt::img::CImage::DISABLE_JPEG_COMPRESSION(false);
  mrpt::img::CImage::SERIALIZATION_JPEG_QUALITY(80);
  {
    RawlogWriter embedded((dir / "embedded.rawlog").string());
    embedded.Write(*pano);
    embedded.Commit();
  }
  RawlogWriterOptions o;
  o.images = ImageStorage::kExternal;
  o.image_format = ExternalImageFormat::kJpeg;
  o.jpeg_quality = 80;
  RawlogWriter external((dir / "external.rawlog").string(), o);
  external.Write(*pano);
  external.Commit();
  ASSERT_TRUE(fs::exists(dir / "external_Images" / "img_PANO_1800000007.000000000.jpg"));

  const auto a = std::dynamic_pointer_cast<mrpt::obs::CObservationImage>(ReadAll(dir / "embedded.rawlog").at(0));
  const auto b = std::dynamic_pointer_cast<mrpt::obs::CObservationImage>(ReadAll(dir / "external.rawlog").at(0));
  ASSERT_TRUE(a && b);
  mrpt::img::CImage::setImagesPathBase((dir / "external_Images").string());
  mrpt::img::CImage from_file;
  from_file.copyFromForceLoad(b->image);
  EXPECT_TRUE(SamePixels(from_file, a->image));
  EXPECT_FALSE(SamePixels(from_file, pano->image));  // it is a JPEG
  // The embedded rawlog is the bigger by about the file's size.
  EXPECT_GT(fs::file_size(dir / "embedded.rawlog"), fs::file_size(dir / "external.rawlog") + external.image_bytes() / 2);
}

TEST_F(RawlogWriterImages, GzipIsReadByMrptAndSmaller) {
  TempDir dir;
  std::vector<mrpt::obs::CObservation::Ptr> obs;
  for (int i = 0; i < 20; ++i) obs.push_back(Rgbd(10.0 + i, 10 + i));
  RawlogWriterOptions gz;
  gz.gzip_level = 6;
  RawlogWriter plain((dir / "plain.rawlog").string()), zipped((dir / "zipped.rawlog").string(), gz);
  for (const auto& o : obs) {
    plain.Write(*o);
    zipped.Write(*o);
  }
  plain.Commit();
  zipped.Commit();
  EXPECT_EQ(zipped.bytes_written(), fs::file_size(dir / "zipped.rawlog"));
  EXPECT_LT(fs::file_size(dir / "zipped.rawlog"), fs::file_size(dir / "plain.rawlog"));
  std::ifstream in(dir / "zipped.rawlog", std::ios::binary);
  unsigned char magic[2] = {0, 0};
  in.read(reinterpret_cast<char*>(magic), 2);
  EXPECT_EQ(magic[0], 0x1f);
  EXPECT_EQ(magic[1], 0x8b);
  const auto back = ReadAll(dir / "zipped.rawlog");
  ASSERT_EQ(back.size(), obs.size());
  for (size_t i = 0; i < obs.size(); ++i) EXPECT_EQ(back[i]->timestamp, obs[i]->timestamp);
}

TEST_F(RawlogWriterImages, NeverReplacesARecordingOrItsImages) {
  TempDir dir;
  RawlogWriterOptions o;
  o.images = ImageStorage::kExternal;
  {
    std::ofstream(dir / "old.rawlog") << "old";
    try {
      RawlogWriter w((dir / "old.rawlog").string(), o);
      FAIL() << "an existing rawlog was accepted";
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find((dir / "old.rawlog").string() + ": exists"), std::string::npos) << e.what();
    }
    std::ifstream in(dir / "old.rawlog");
    std::string text;
    in >> text;
    EXPECT_EQ(text, "old");
  }
  fs::create_directory(dir / "run_Images");
  try {
    RawlogWriter w((dir / "run.rawlog").string(), o);
    FAIL() << "an existing images folder was accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "run_Images").string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "run.rawlog"));
  // An uncommitted writer leaves nothing behind.
  {
    RawlogWriter w((dir / "other.rawlog").string(), o);
    w.Write(*Panorama(1.0, 5));
  }
  EXPECT_FALSE(fs::exists(dir / "other.rawlog"));
  EXPECT_FALSE(fs::exists(dir / "other_Images"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator{}), 2);  // old.rawlog, run_Images
}

TEST(RawlogWriterOptions, ValidatesAndParses) {
  RawlogWriterOptions o;
  EXPECT_FALSE(o.Validate());
  o.gzip_level = 10;
  ASSERT_TRUE(o.Validate());
  EXPECT_NE(o.Validate()->find("gzip_level = 10"), std::string::npos);
  o.gzip_level = 9;
  o.jpeg_quality = 0;
  ASSERT_TRUE(o.Validate());
  EXPECT_NE(o.Validate()->find("jpeg_quality"), std::string::npos);
  EXPECT_THROW(RawlogWriter("/tmp/never-written.rawlog", o), UsageError);
  EXPECT_EQ(ParseImageStorage("external"), ImageStorage::kExternal);
  EXPECT_EQ(ParseImageStorage("embedded"), ImageStorage::kEmbedded);
  EXPECT_FALSE(ParseImageStorage("inline"));
  EXPECT_EQ(ParseExternalImageFormat("jpg"), ExternalImageFormat::kJpeg);
  EXPECT_EQ(ParseExternalImageFormat("png"), ExternalImageFormat::kPng);
  EXPECT_FALSE(ParseExternalImageFormat("bmp"));
  EXPECT_EQ(ExternalImagesDirFor("/a/b/day.rawlog"), "/a/b/day_Images");
  EXPECT_EQ(ExternalImagesDirFor("day.rawlog"), "day_Images");
}

}  // namespace
}  // namespace evermap::io
