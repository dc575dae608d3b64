#include "evermap/io/rawlog_writer.h"

#include <mrpt/io/CStream.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/serialization/CSerializable.h>

#include "evermap/core/atomic_file.h"
#include "evermap/core/error.h"

namespace evermap::io {
namespace {

// An append-only MRPT stream over an AtomicFileWriter, so MRPT's serialiser
// writes straight into the temporary file.
class AtomicFileStream : public mrpt::io::CStream {
 public:
  explicit AtomicFileStream(AtomicFileWriter& file) : file_(file) {}
  size_t Read(void*, size_t) override { throw UsageError("rawlog writer: stream is write-only"); }
  size_t Write(const void* data, size_t n) override {
    file_.Write({static_cast<const uint8_t*>(data), n});
    return n;
  }
  uint64_t Seek(int64_t, mrpt::io::CStream::TSeekOrigin) override {
    throw UsageError("rawlog writer: stream is not seekable");
  }
  uint64_t getTotalBytesCount() const override { return file_.bytes_written(); }
  uint64_t getPosition() const override { return file_.bytes_written(); }

 private:
  AtomicFileWriter& file_;
};

}  // namespace

struct RawlogWriter::Impl {
  explicit Impl(std::string path) : file(std::move(path)), stream(file) {}
  AtomicFileWriter file;
  AtomicFileStream stream;
};

RawlogWriter::RawlogWriter(std::string path) : impl_(std::make_unique<Impl>(std::move(path))) {}
RawlogWriter::~RawlogWriter() = default;

void RawlogWriter::Write(const mrpt::serialization::CSerializable& object) {
  auto archive = mrpt::serialization::archiveFrom(impl_->stream);
  archive << object;
  ++entries_;
}

void RawlogWriter::Commit() { impl_->file.Commit(); }
const std::string& RawlogWriter::path() const { return impl_->file.path(); }
uint64_t RawlogWriter::bytes_written() const { return impl_->file.bytes_written(); }

}  // namespace evermap::io
