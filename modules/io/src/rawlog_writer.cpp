#include "evermap/io/rawlog_writer.h"

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/io/CStream.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/serialization/CSerializable.h>
#include <zlib.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "evermap/core/atomic_file.h"
#include "evermap/core/error.h"
#include "evermap/core/options.h"
#include "external_images.h"

namespace evermap::io {
namespace {

namespace fs = std::filesystem;

// An append-only MRPT stream over an AtomicFileWriter, so MRPT's serialiser
// writes straight into the temporary file, through a gzip deflater when
// gzip_level > 0.
class AtomicFileStream : public mrpt::io::CStream {
 public:
  AtomicFileStream(AtomicFileWriter& file, int gzip_level) : file_(file), gzip_(gzip_level > 0) {
    if (gzip_ && deflateInit2(&zs_, gzip_level, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
      throw IoError(file_.path() + ": zlib could not initialise");
    }
  }
  ~AtomicFileStream() override {
    if (gzip_) deflateEnd(&zs_);
  }
  AtomicFileStream(const AtomicFileStream&) = delete;
  AtomicFileStream& operator=(const AtomicFileStream&) = delete;

  size_t Read(void*, size_t) override { throw UsageError("rawlog writer: stream is write-only"); }
  size_t Write(const void* data, size_t n) override {
    raw_bytes_ += n;
    if (!gzip_) {
      file_.Write({static_cast<const uint8_t*>(data), n});
      return n;
    }
    zs_.next_in = static_cast<Bytef*>(const_cast<void*>(data));
    zs_.avail_in = static_cast<uInt>(n);
    Deflate(Z_NO_FLUSH);
    return n;
  }
  uint64_t Seek(int64_t, mrpt::io::CStream::TSeekOrigin) override {
    throw UsageError("rawlog writer: stream is not seekable");
  }
  uint64_t getTotalBytesCount() const override { return raw_bytes_; }
  uint64_t getPosition() const override { return raw_bytes_; }

  // Ends the gzip member (no-op for a plain file).
  void Finish() {
    if (!gzip_ || finished_) return;
    zs_.next_in = nullptr;
    zs_.avail_in = 0;
    Deflate(Z_FINISH);
    finished_ = true;
  }

 private:
  void Deflate(int flush) {
    uint8_t out[1 << 16];
    for (;;) {
      zs_.next_out = out;
      zs_.avail_out = sizeof out;
      const int rc = deflate(&zs_, flush);
      if (rc == Z_STREAM_ERROR) throw IoError(file_.path() + ": zlib deflate failed");
      const size_t produced = sizeof out - zs_.avail_out;
      if (produced > 0) file_.Write({out, produced});
      if (flush == Z_FINISH ? rc == Z_STREAM_END : (zs_.avail_in == 0 && zs_.avail_out != 0)) break;
    }
  }

  AtomicFileWriter& file_;
  bool gzip_;
  bool finished_ = false;
  z_stream zs_{};
  uint64_t raw_bytes_ = 0;
};

// The process umask, read without setting it (as core/atomic_file.cpp
// does); 022 if /proc does not tell.
unsigned CurrentUmask() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("Umask:", 0) == 0) return static_cast<unsigned>(std::stoul(line.substr(6), nullptr, 8));
  }
  return 022;
}

// Makes "<images_dir>.tmp.XXXXXX" (mkdtemp) with the permissions mkdir(2)
// would give the folder (mkdtemp's are 0700); IoError naming it otherwise.
std::string MakeTempDir(const std::string& images_dir) {
  std::string pattern = images_dir + ".tmp.XXXXXX";
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  errno = 0;
  if (::mkdtemp(buffer.data()) == nullptr) {
    throw IoError(ErrnoMessage("cannot create the images folder " + pattern, errno));
  }
  std::error_code ec;
  fs::permissions(buffer.data(), static_cast<fs::perms>(0777u & ~CurrentUmask()), ec);
  return buffer.data();
}

}  // namespace

std::optional<std::string> RawlogWriterOptions::Validate() const {
  config::Validator v;
  v.Check(jpeg_quality >= 1 && jpeg_quality <= 100, "jpeg_quality", jpeg_quality, "must be in 1..100");
  v.Check(gzip_level >= 0 && gzip_level <= 9, "gzip_level", gzip_level, "must be in 0..9");
  return v.Error();
}

std::optional<ImageStorage> ParseImageStorage(const std::string& name) {
  if (name == "embedded") return ImageStorage::kEmbedded;
  if (name == "external") return ImageStorage::kExternal;
  return std::nullopt;
}

std::optional<ExternalImageFormat> ParseExternalImageFormat(const std::string& name) {
  if (name == "png") return ExternalImageFormat::kPng;
  if (name == "jpg" || name == "jpeg") return ExternalImageFormat::kJpeg;
  return std::nullopt;
}

const char* ExternalImageExtension(ExternalImageFormat format) {
  return format == ExternalImageFormat::kJpeg ? "jpg" : "png";
}

std::string ExternalImagesDirFor(const std::string& rawlog_path) {
  const fs::path p(rawlog_path);
  return (p.parent_path() / (p.stem().string() + "_Images")).string();
}

struct RawlogWriter::Impl {
  Impl(std::string path, const RawlogWriterOptions& o)
      : options(o), file(std::move(path)), stream(file, o.gzip_level) {}
  ~Impl() {
    if (!temp_images_dir.empty()) {
      std::error_code ec;
      fs::remove_all(temp_images_dir, ec);  // our own temporary folder, our files only
    }
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  RawlogWriterOptions options;
  AtomicFileWriter file;
  AtomicFileStream stream;
  std::string images_dir;       // external images: the final folder
  std::string temp_images_dir;  // while writing; empty once renamed
  TempPathGuard images_guard;
  std::unique_ptr<internal::ImageExternaliser> images;
};

namespace {

void RefuseExisting(const std::string& path, const std::string& images_dir) {
  std::error_code ec;
  if (fs::symlink_status(path, ec).type() != fs::file_type::not_found) {
    throw UsageError(path + ": exists; a rawlog with external images never replaces a file (its images folder " +
                     images_dir + " would no longer match); choose another output or remove it");
  }
  if (fs::symlink_status(images_dir, ec).type() != fs::file_type::not_found) {
    throw UsageError(images_dir + ": the external images folder of " + path +
                     " exists already; refusing to mix images of two recordings; choose another output or remove it");
  }
}

}  // namespace

RawlogWriter::RawlogWriter(std::string path) : RawlogWriter(std::move(path), RawlogWriterOptions{}) {}

RawlogWriter::RawlogWriter(std::string path, const RawlogWriterOptions& options) {
  if (auto e = options.Validate()) throw UsageError("rawlog writer: " + *e);
  std::string images_dir;
  if (options.images == ImageStorage::kExternal) {
    images_dir = ExternalImagesDirFor(path);
    RefuseExisting(path, images_dir);
  }
  impl_ = std::make_unique<Impl>(std::move(path), options);
  if (options.images == ImageStorage::kExternal) {
    impl_->images_dir = images_dir;
    impl_->temp_images_dir = MakeTempDir(images_dir);
    impl_->images_guard = TempPathGuard(impl_->temp_images_dir, TempPathGuard::Kind::kDirectory);
    impl_->images = std::make_unique<internal::ImageExternaliser>(impl_->temp_images_dir, options.image_format,
                                                                  options.jpeg_quality);
  }
}

RawlogWriter::~RawlogWriter() = default;

void RawlogWriter::Write(const mrpt::serialization::CSerializable& object) {
  auto archive = mrpt::serialization::archiveFrom(impl_->stream);
  if (impl_->images) {
    if (const auto copy = impl_->images->Externalise(object)) {
      archive << *copy;
      ++entries_;
      return;
    }
  }
  archive << object;
  ++entries_;
}

void RawlogWriter::Commit() {
  impl_->stream.Finish();
  if (impl_->temp_images_dir.empty()) {
    impl_->file.Commit();
    return;
  }
  std::error_code ec;
  if (fs::symlink_status(impl_->images_dir, ec).type() != fs::file_type::not_found) {
    throw IoError(impl_->images_dir + ": appeared while recording " + impl_->file.path() +
                  "; the recording is not committed");
  }
  if (fs::symlink_status(impl_->file.path(), ec).type() != fs::file_type::not_found) {
    throw IoError(impl_->file.path() + ": appeared while recording; the recording is not committed");
  }
  fs::rename(impl_->temp_images_dir, impl_->images_dir, ec);
  if (ec) {
    throw IoError("cannot rename " + impl_->temp_images_dir + " to " + impl_->images_dir + ": " + ec.message());
  }
  impl_->images_guard.Release();
  impl_->temp_images_dir.clear();
  try {
    impl_->file.Commit();
  } catch (...) {
    if (!impl_->file.committed()) fs::remove_all(impl_->images_dir, ec);  // ours, renamed a moment ago
    throw;
  }
}

const std::string& RawlogWriter::path() const { return impl_->file.path(); }
const RawlogWriterOptions& RawlogWriter::options() const { return impl_->options; }
uint64_t RawlogWriter::bytes_written() const { return impl_->file.bytes_written(); }
const std::string& RawlogWriter::images_dir() const { return impl_->images_dir; }
uint64_t RawlogWriter::image_files() const { return impl_->images ? impl_->images->files() : 0; }
uint64_t RawlogWriter::image_bytes() const { return impl_->images ? impl_->images->bytes() : 0; }

}  // namespace evermap::io
