// Rawlogs whose images are external files (io/images_directory.h,
// rawlog_source.h): RawlogSource finds them in <stem>_Images as MRPT's
// readers do, loads them when the pipeline needs the pixels, restores MRPT's
// image path base afterwards, and a missing file is a DataError naming the
// rawlog, the entry and the image path - only when the pixels are needed.
#include <gtest/gtest.h>

#include <mrpt/img/CImage.h>
#include <mrpt/obs/CObservationImage.h>

#include <filesystem>
#include <string>
#include <vector>

#include "error_messages.h"
#include "evermap/core/error.h"
#include "evermap/io/images_directory.h"
#include "evermap/io/rawlog_source.h"
#include "evermap/io/rawlog_writer.h"
#include "test_files.h"

namespace evermap::io {
namespace {

using evermap::testing::TempDir;
namespace fs = std::filesystem;

constexpr int kImages = 3;

// <dir>/<name>.rawlog with kImages panoramas whose images are the files
// pano_<i>.png of `images_dir` (created), each 24 x 12 grey with every
// pixel = 10 * (i + 1). The observations hold only the relative file names.
fs::path WriteExternalRawlog(const fs::path& dir, const std::string& name, const std::string& images_dir) {
  fs::create_directories(dir / images_dir);
  const fs::path rawlog = dir / (name + ".rawlog");
  RawlogWriter writer(rawlog.string());
  for (int i = 0; i < kImages; ++i) {
    mrpt::img::CImage pixels(24, 12, mrpt::img::CH_GRAY);
    for (unsigned y = 0; y < 12; ++y) {
      uint8_t* row = pixels.ptrLine<uint8_t>(y);
      for (unsigned x = 0; x < 24; ++x) row[x] = static_cast<uint8_t>(10 * (i + 1));
    }
    const std::string file = "pano_" + std::to_string(i) + ".png";
    EXPECT_TRUE(pixels.saveToFile((dir / images_dir / file).string()));
    mrpt::obs::CObservationImage obs;
    obs.sensorLabel = "PANO";
    obs.timestamp = mrpt::Clock::fromDouble(1'000'000.0 + i);
    obs.image.setExternalStorage(file);
    writer.Write(obs);
  }
  writer.Commit();
  return rawlog;
}

// Runs `source`, loading every image; the first pixel of each.
std::vector<int> FirstPixels(RawlogSource& source) {
  std::vector<int> out;
  source.Run([&](const SourceItem& item) {
    const auto* img = dynamic_cast<const mrpt::obs::CObservationImage*>(item.observation);
    if (img == nullptr) return;
    EXPECT_TRUE(img->image.isExternallyStored());
    img->image.forceLoad();
    EXPECT_EQ(img->image.getWidth(), 24u);
    out.push_back(*img->image.ptrLine<uint8_t>(0));
  });
  return out;
}

TEST(RawlogExternalImages, LoadedFromTheImagesFolderBesideTheRawlog) {
  TempDir tmp;
  const fs::path rawlog = WriteExternalRawlog(tmp.path(), "day", "day_Images");
  const std::string before = mrpt::img::CImage::getImagesPathBase();
  RawlogSource source(rawlog.string());
  EXPECT_EQ(FirstPixels(source), (std::vector<int>{10, 20, 30}));
  EXPECT_EQ(mrpt::img::CImage::getImagesPathBase(), before);  // restored
}

TEST(RawlogExternalImages, DetectsTheFoldersMrptLooksFor) {
  TempDir tmp;
  const fs::path rawlog = tmp.path() / "run.rawlog";
  ImagesDirectory d = DetectImagesDirectory(rawlog.string());
  EXPECT_FALSE(d.exists);
  EXPECT_EQ(d.path, (tmp.path() / "run_Images").string());  // where they should be

  fs::create_directories(tmp.path() / "Images");  // MRPT's last resort
  d = DetectImagesDirectory(rawlog.string());
  EXPECT_TRUE(d.exists);
  EXPECT_EQ(d.path, (tmp.path() / "Images").string());

  fs::create_directories(tmp.path() / "run_images");
  EXPECT_EQ(DetectImagesDirectory(rawlog.string()).path, (tmp.path() / "run_images").string());
  fs::create_directories(tmp.path() / "run_Images");
  EXPECT_EQ(DetectImagesDirectory(rawlog.string()).path, (tmp.path() / "run_Images").string());

  // A lower-case folder works for reading too.
  const fs::path other = WriteExternalRawlog(tmp.path(), "other", "other_images");
  RawlogSource source(other.string());
  EXPECT_EQ(FirstPixels(source), (std::vector<int>{10, 20, 30}));
}

TEST(RawlogExternalImages, AMissingImageIsADataErrorOnlyWhenThePixelsAreNeeded) {
  TempDir tmp;
  const fs::path rawlog = WriteExternalRawlog(tmp.path(), "day", "day_Images");
  const fs::path gone = tmp.path() / "day_Images" / "pano_1.png";
  fs::remove(gone);

  // The scan and decoding never load images: a pipeline that does not need
  // the pixels reads the whole rawlog.
  RawlogSource labels_only(rawlog.string());
  int seen = 0;
  labels_only.Run([&](const SourceItem& item) { seen += item.observation->sensorLabel == "PANO"; });
  EXPECT_EQ(seen, kImages);

  RawlogSource source(rawlog.string());
  const std::string before = mrpt::img::CImage::getImagesPathBase();
  const std::string message = testing::DataErrorMessage([&] { FirstPixels(source); });
  EXPECT_NE(message.find(rawlog.string() + ": entry 1: CObservationImage \"PANO\": its external image " +
                         gone.string() + " does not exist"),
            std::string::npos)
      << message;
  EXPECT_EQ(mrpt::img::CImage::getImagesPathBase(), before);

  // Without any images folder the message says where it was looked for.
  fs::remove_all(tmp.path() / "day_Images");
  RawlogSource no_folder(rawlog.string());
  const std::string none = testing::DataErrorMessage([&] { FirstPixels(no_folder); });
  EXPECT_NE(none.find(": entry 0: CObservationImage \"PANO\": its external image " + (tmp.path() / "day_Images" / "pano_0.png").string() +
                      " does not exist (there is no images folder " + (tmp.path() / "day_Images").string() + ")"),
            std::string::npos)
      << none;
}

TEST(RawlogExternalImages, AnUndecodableImageFileIsADataError) {
  TempDir tmp;
  const fs::path rawlog = WriteExternalRawlog(tmp.path(), "day", "day_Images");
  testing::WriteBytes(tmp.path() / "day_Images" / "pano_2.png", {'n', 'o', 't', ' ', 'p', 'n', 'g'});
  RawlogSource source(rawlog.string());
  const std::string message = testing::DataErrorMessage([&] { FirstPixels(source); });
  EXPECT_NE(message.find(rawlog.string() + ": entry 2: CObservationImage \"PANO\": cannot load its external image"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("pano_2.png"), std::string::npos) << message;
}

TEST(RawlogExternalImages, MissingExternalImageNamesTheFirstMissingFile) {
  TempDir tmp;
  mrpt::obs::CObservationImage obs;
  EXPECT_FALSE(MissingExternalImage(obs).has_value());  // embedded (empty) image
  obs.image.setExternalStorage("nothing_here.png");
  const ScopedImagesPathBase base(tmp.path().string());
  EXPECT_EQ(MissingExternalImage(obs), (tmp.path() / "nothing_here.png").string());
  testing::WriteBytes(tmp.path() / "nothing_here.png", {1});
  EXPECT_FALSE(MissingExternalImage(obs).has_value());
  obs.image.setExternalStorage("x");  // shorter than MRPT's lazy-load path rule accepts: no assertion
  EXPECT_EQ(MissingExternalImage(obs), (tmp.path() / "x").string());
}

}  // namespace
}  // namespace evermap::io
