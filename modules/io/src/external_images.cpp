#include "external_images.h"

#include <mrpt/core/Clock.h>
#include <mrpt/img/CImage.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/obs/CObservationImage.h>
#include <mrpt/obs/CObservationStereoImages.h>
#include <mrpt/system/filesystem.h>
#include <mrpt/system/string_utils.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>

#include "evermap/core/error.h"

namespace evermap::io::internal {
namespace {

// Whether `image` holds pixels that can be moved to a file.
bool Movable(const mrpt::img::CImage& image) { return !image.isExternallyStored() && !image.isEmpty(); }

// "<label>_<seconds, %.09f>", as `rawlog-edit --externalize` names files.
std::string LabelTime(const mrpt::obs::CObservation& obs) {
  char t[64];
  std::snprintf(t, sizeof t, "_%.09f", mrpt::Clock::toDouble(obs.timestamp));
  return mrpt::system::fileNameStripInvalidChars(mrpt::system::trim(obs.sensorLabel)) + t;
}

void WriteBytes(const std::string& path, const void* data, size_t n) {
  errno = 0;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) throw IoError(ErrnoMessage("cannot create the image file " + path, errno));
  const bool ok = std::fwrite(data, 1, n, f) == n;
  const int write_errno = errno;
  if (std::fclose(f) != 0 || !ok) {
    throw IoError(ErrnoMessage("cannot write the image file " + path, ok ? errno : write_errno));
  }
}

}  // namespace

ImageExternaliser::ImageExternaliser(std::string folder, ExternalImageFormat format, int jpeg_quality)
    : folder_(std::move(folder)), format_(format), jpeg_quality_(jpeg_quality) {}

void ImageExternaliser::Move(const mrpt::img::CImage& image, const std::string& stem, mrpt::img::CImage& target) {
  const std::string ext = std::string(".") + ExternalImageExtension(format_);
  std::string name = stem + ext;
  for (int n = 2; !names_.insert(name).second; ++n) name = stem + "_" + std::to_string(n) + ext;
  const std::string path = folder_ + "/" + name;
  if (format_ == ExternalImageFormat::kJpeg) {
    // The bytes MRPT embeds for a colour image at this quality.
    mrpt::io::CMemoryStream jpeg;
    image.saveToStreamAsJPEG(jpeg, jpeg_quality_);
    WriteBytes(path, jpeg.getRawBufferData(), jpeg.getTotalBytesCount());
    bytes_ += jpeg.getTotalBytesCount();
  } else {
    if (!image.saveToFile(path)) throw IoError("cannot write the image file " + path);
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) throw IoError("cannot write the image file " + path + ": " + ec.message());
    bytes_ += size;
  }
  ++files_;
  target.setExternalStorage(name);
}

std::shared_ptr<mrpt::serialization::CSerializable> ImageExternaliser::Externalise(
    const mrpt::serialization::CSerializable& object) {
  using namespace mrpt::obs;
  if (const auto* mono = dynamic_cast<const CObservationImage*>(&object)) {
    if (!Movable(mono->image)) return nullptr;
    auto copy = std::make_shared<CObservationImage>(*mono);
    Move(mono->image, "img_" + LabelTime(*mono), copy->image);
    return copy;
  }
  if (const auto* stereo = dynamic_cast<const CObservationStereoImages*>(&object)) {
    const bool left = Movable(stereo->imageLeft), right = stereo->hasImageRight && Movable(stereo->imageRight);
    if (!left && !right) return nullptr;
    auto copy = std::make_shared<CObservationStereoImages>(*stereo);
    const std::string stem = "img_" + LabelTime(*stereo);
    if (left) Move(stereo->imageLeft, stem + "_left", copy->imageLeft);
    if (right) Move(stereo->imageRight, stem + "_right", copy->imageRight);
    return copy;
  }
  if (const auto* scan = dynamic_cast<const CObservation3DRangeScan*>(&object)) {
    const bool intensity = scan->hasIntensityImage && Movable(scan->intensityImage);
    const bool confidence = scan->hasConfidenceImage && Movable(scan->confidenceImage);
    if (!intensity && !confidence) return nullptr;
    auto copy = std::make_shared<CObservation3DRangeScan>(*scan);
    const std::string stem = "3DCAM_" + LabelTime(*scan);
    if (intensity) Move(scan->intensityImage, stem + "_INT", copy->intensityImage);
    if (confidence) Move(scan->confidenceImage, stem + "_CONF", copy->confidenceImage);
    return copy;
  }
  return nullptr;
}

}  // namespace evermap::io::internal
