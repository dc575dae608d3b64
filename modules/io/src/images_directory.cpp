#include "evermap/io/images_directory.h"

#include <mrpt/img/CImage.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/obs/CObservationImage.h>
#include <mrpt/obs/CObservationStereoImages.h>

#include <filesystem>
#include <vector>

namespace evermap::io {
namespace {

namespace fs = std::filesystem;

std::string Normal(const fs::path& p) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(p, ec);  // fails only without a working directory
  return (ec ? p : absolute).lexically_normal().string();
}

// MRPT's rule (mrpt::io::lazy_load_absolute_path), without its assertion on
// names of fewer than three characters, which a damaged rawlog can hold.
std::string AbsoluteImagePath(const std::string& name) {
  const fs::path p(name);
  if (p.is_absolute()) return name;
  return (fs::path(mrpt::img::CImage::getImagesPathBase()) / p).string();
}

std::optional<std::string> Missing(const mrpt::img::CImage& image) {
  if (!image.isExternallyStored()) return std::nullopt;
  const std::string path = AbsoluteImagePath(image.getExternalStorageFile());
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) return std::nullopt;
  return path;
}

}  // namespace

ImagesDirectory DetectImagesDirectory(const std::string& rawlog_path) {
  const fs::path rawlog(rawlog_path);
  const fs::path dir = rawlog.parent_path();
  const std::string stem = rawlog.stem().string();
  for (const fs::path& candidate :
       {dir / (stem + "_Images"), dir / (stem + "_images"), dir / (stem + "_IMAGES"), dir / "Images"}) {
    std::error_code ec;
    if (fs::is_directory(candidate, ec)) return {Normal(candidate), true};
  }
  return {Normal(dir / (stem + "_Images")), false};
}

ScopedImagesPathBase::ScopedImagesPathBase(const std::string& directory)
    : previous_(mrpt::img::CImage::getImagesPathBase()) {
  mrpt::img::CImage::setImagesPathBase(directory);
}

ScopedImagesPathBase::~ScopedImagesPathBase() { mrpt::img::CImage::setImagesPathBase(previous_); }

std::optional<std::string> MissingExternalImage(const mrpt::obs::CObservation& observation) {
  using namespace mrpt::obs;
  std::vector<const mrpt::img::CImage*> images;
  if (const auto* img = dynamic_cast<const CObservationImage*>(&observation)) {
    images.push_back(&img->image);
  } else if (const auto* rgbd = dynamic_cast<const CObservation3DRangeScan*>(&observation)) {
    if (rgbd->hasIntensityImage) images.push_back(&rgbd->intensityImage);
  } else if (const auto* stereo = dynamic_cast<const CObservationStereoImages*>(&observation)) {
    images.push_back(&stereo->imageLeft);
    if (stereo->hasImageRight) images.push_back(&stereo->imageRight);
    if (stereo->hasImageDisparity) images.push_back(&stereo->imageDisparity);
  }
  for (const mrpt::img::CImage* image : images) {
    if (auto missing = Missing(*image)) return missing;
  }
  return std::nullopt;
}

}  // namespace evermap::io
