// Writing rawlogs in MRPT's plain-observation format (a sequence of
// serialised CObservation objects), readable by rawlog-edit, RawLogViewer and
// CRawlog::loadFromRawLogFile.
//
// The file appears only when Commit() succeeds: entries go to a temporary
// file beside the target (core/atomic_file.h), so an interrupted recording
// never leaves a half-written rawlog under the requested name.
//
// Options (RawlogWriterOptions; the one-argument constructor keeps the
// defaults: images embedded, no compression, an existing file replaced
// atomically as every evermap output is):
//  - gzip_level 1..9 compresses the whole file as rawlog-grabber does (one
//    gzip member; MRPT's readers and evermap's open .rawlog files either
//    way). 0 writes the plain stream.
//  - images kExternal stores images the way MRPT's rawlog-grabber
//    (CCameraSensor's external_images_format) and `rawlog-edit
//    --externalize` do: every image is written as a file in the folder
//    ExternalImagesDirFor(path) = "<dir>/<stem>_Images" beside the rawlog,
//    and the observation holds only its relative file name
//    (CImage::setExternalStorage). MRPT resolves it against
//    CImage::setImagesPathBase, which rawlog-edit and RawLogViewer set to
//    CRawlog::detectImagesDirectory(rawlog) - that very folder. File names
//    follow `rawlog-edit --externalize`:
//        CObservationImage          img_<label>_<t>.<ext>
//        CObservationStereoImages   img_<label>_<t>_left|_right.<ext> (a
//                                   disparity image stays embedded)
//        CObservation3DRangeScan    3DCAM_<label>_<t>_INT.<ext> (intensity),
//                                   3DCAM_<label>_<t>_CONF.<ext> (confidence)
//    with <label> the sensor label stripped of characters invalid in file
//    names and <t> the timestamp in seconds, "%.09f" (a repeated name gets
//    "_2", "_3"... before the extension). A 3D scan's depth image and point
//    cloud stay embedded: MRPT loads external ones only on an explicit
//    CObservation3DRangeScan::load(), which readers that do not know about
//    them never call, while an external CImage loads itself on first use.
//    Observations inside a CSensoryFrame are written as they are.
//    Formats: PNG (lossless, cv::imwrite) or JPEG; a JPEG file holds exactly
//    the bytes MRPT would embed at that quality (CImage::saveToStreamAsJPEG),
//    so reading the external rawlog gives the pixels reading an embedded
//    one does (at SERIALIZATION_JPEG_QUALITY == jpeg_quality).
//    The caller's observations are never modified (shallow copies are
//    externalised). Images go to a temporary folder
//    "<dir>/<stem>_Images.tmp.XXXXXX", renamed into place by Commit() just
//    before the rawlog; without a Commit the destructor (or SIGINT/SIGTERM,
//    core/signal_cleanup.h) removes it with its files. With external images
//    the writer never replaces anything: an existing rawlog or images folder
//    is a UsageError naming it, at construction (and IoError at Commit if
//    one appeared meanwhile).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace mrpt::serialization {
class CSerializable;
}

namespace evermap::io {

enum class ImageStorage { kEmbedded, kExternal };
enum class ExternalImageFormat { kPng, kJpeg };

struct RawlogWriterOptions {
  ImageStorage images = ImageStorage::kEmbedded;
  ExternalImageFormat image_format = ExternalImageFormat::kPng;  // MRPT's default external_images_format
  int jpeg_quality = 95;  // 1..100, JPEG files only (MRPT's default external_images_jpeg_quality)
  int gzip_level = 0;     // 0 = plain file, 1..9 = gzip
  // Message naming the field, value and rule; nullopt if valid.
  std::optional<std::string> Validate() const;
};

// "embedded" | "external"; "png" | "jpg" (also "jpeg"); nullopt otherwise.
std::optional<ImageStorage> ParseImageStorage(const std::string& name);
std::optional<ExternalImageFormat> ParseExternalImageFormat(const std::string& name);
// "png" or "jpg", the extension of the files.
const char* ExternalImageExtension(ExternalImageFormat format);

// "<dir>/<stem>_Images" for "<dir>/<stem>.<ext>": the folder MRPT's
// CRawlog::detectImagesDirectory looks for first.
std::string ExternalImagesDirFor(const std::string& rawlog_path);

class RawlogWriter {
 public:
  // IoError naming `path` if its directory is missing or not writable.
  explicit RawlogWriter(std::string path);
  // As above, plus UsageError for invalid options and, with external
  // images, for an existing `path` or images folder (named).
  RawlogWriter(std::string path, const RawlogWriterOptions& options);
  ~RawlogWriter();
  RawlogWriter(const RawlogWriter&) = delete;
  RawlogWriter& operator=(const RawlogWriter&) = delete;

  // Appends one serialised object (normally an observation), its images
  // written as files first when they are external. IoError on a write
  // failure (e.g. disk full), naming the file.
  void Write(const mrpt::serialization::CSerializable& object);
  // Finishes the gzip stream, renames the images folder into place (external
  // images), then flushes and renames the file into place (see
  // AtomicFileWriter::Commit). If renaming the rawlog fails, the images
  // folder is removed again.
  void Commit();

  const std::string& path() const;
  const RawlogWriterOptions& options() const;
  uint64_t entries() const { return entries_; }
  // Bytes of the rawlog file itself (compressed, if gzip).
  uint64_t bytes_written() const;
  // External images: the folder (empty otherwise), files and their bytes.
  const std::string& images_dir() const;
  uint64_t image_files() const;
  uint64_t image_bytes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  uint64_t entries_ = 0;
};

}  // namespace evermap::io
