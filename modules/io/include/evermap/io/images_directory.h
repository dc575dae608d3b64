// Images a rawlog keeps in files beside it (MRPT's external storage).
//
// rawlog-grabber and CCameraSensor (and `rawlog-edit --externalize`) store
// each image as a file in a folder beside the rawlog and serialise only its
// name; MRPT loads the pixels lazily, on first access, from the file name
// relative to one process-wide base directory (CImage::setImagesPathBase).
// MRPT's readers (RawLogViewer, rawlog-edit) set that base to the folder
// CRawlog::detectImagesDirectory finds; evermap follows the same convention:
// for <dir>/<stem>.rawlog (stem: the file name without its last extension)
// the first existing folder of
//   <dir>/<stem>_Images, <dir>/<stem>_images, <dir>/<stem>_IMAGES, <dir>/Images
// and, if none exists, <dir>/<stem>_Images (where the images should be, so
// a message about a missing image names the expected place).
//
// A missing file is only an error when someone needs the pixels:
// MissingExternalImage() tells which file of an observation is missing, for
// the message (io/rawlog_source.h turns it into a DataError naming the
// rawlog, the entry and the path).
#pragma once

#include <optional>
#include <string>

namespace mrpt::obs {
class CObservation;
}

namespace evermap::io {

struct ImagesDirectory {
  std::string path;     // absolute, lexically normal
  bool exists = false;  // false: the default <stem>_Images, not on disk
};

// The external images folder of the rawlog at `rawlog_path` (see above).
ImagesDirectory DetectImagesDirectory(const std::string& rawlog_path);

// Sets MRPT's image path base for its lifetime and restores the previous
// one afterwards. The base is process-global: two threads reading rawlogs
// with external images at once would race (evermap reads one at a time).
class ScopedImagesPathBase {
 public:
  explicit ScopedImagesPathBase(const std::string& directory);
  ~ScopedImagesPathBase();
  ScopedImagesPathBase(const ScopedImagesPathBase&) = delete;
  ScopedImagesPathBase& operator=(const ScopedImagesPathBase&) = delete;

 private:
  std::string previous_;
};

// The absolute path of the first externally stored image of `observation`
// (CObservationImage, the intensity image of CObservation3DRangeScan, the
// images of CObservationStereoImages) whose file does not exist, resolved
// against the current image path base; nullopt if there is none. Never
// loads an image.
std::optional<std::string> MissingExternalImage(const mrpt::obs::CObservation& observation);

}  // namespace evermap::io
