#include "live_recorder.h"

#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/serialization/CSerializable.h>

#include <cerrno>

#include "evermap/core/error.h"

namespace evermap::io::internal {

struct LiveRecorder::Stream {
  mrpt::io::CFileGZOutputStream file;
};

LiveRecorder::LiveRecorder(std::string path, int gz_level)
    : path_(std::move(path)), stream_(std::make_unique<Stream>()) {
  errno = 0;
  if (!stream_->file.open(path_, gz_level)) {
    throw IoError(ErrnoMessage("cannot create the rawlog " + path_, errno));
  }
  thread_ = std::thread([this] { Loop(); });
}

LiveRecorder::~LiveRecorder() {
  try {
    Close();
  } catch (const std::exception&) {
    // Reported by an explicit Close(); a destructor must not throw.
  }
}

void LiveRecorder::Append(std::shared_ptr<mrpt::serialization::CSerializable> object) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closing_ || !error_.empty()) return;
    queue_.push_back(std::move(object));
  }
  wake_.notify_one();
}

void LiveRecorder::Loop() {
  auto archive = mrpt::serialization::archiveFrom(stream_->file);
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return closing_ || !queue_.empty(); });
    if (queue_.empty()) break;  // closing and drained
    std::shared_ptr<mrpt::serialization::CSerializable> next = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    std::string failure;
    try {
      archive << *next;
    } catch (const std::exception& e) {
      failure = e.what();
    }
    next.reset();
    lock.lock();
    if (!failure.empty()) {
      error_ = failure;
      queue_.clear();
    } else {
      ++written_;
    }
  }
}

void LiveRecorder::Close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;
    closing_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
  stream_->file.close();
  std::lock_guard<std::mutex> lock(mutex_);
  closed_ = true;
  if (!error_.empty()) throw IoError(path_ + ": writing the recording failed: " + error_);
}

uint64_t LiveRecorder::written() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return written_;
}

}  // namespace evermap::io::internal
