// The recording of live operation: every released observation appended to a
// rawlog as rawlog-grabber writes it (plain observations, gzip at the
// configured level, straight into the named file), on a thread of its own,
// so neither the sensors nor the pipeline ever wait for the disk.
//
// Append() only queues; the writer thread serialises in queue order. A
// write failure is kept and reported by Close() (IoError naming the file);
// later appends are then discarded. Close() drains the queue, closes the
// gzip stream (the file is complete and valid from then on) and joins the
// thread; the destructor does the same without throwing. Private to io.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace mrpt::serialization {
class CSerializable;
}

namespace evermap::io::internal {

class LiveRecorder {
 public:
  // IoError if the file cannot be created.
  LiveRecorder(std::string path, int gz_level);
  ~LiveRecorder();
  LiveRecorder(const LiveRecorder&) = delete;
  LiveRecorder& operator=(const LiveRecorder&) = delete;

  void Append(std::shared_ptr<mrpt::serialization::CSerializable> object);
  void Close();

  const std::string& path() const { return path_; }
  uint64_t written() const;

 private:
  struct Stream;
  void Loop();

  std::string path_;
  std::unique_ptr<Stream> stream_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::shared_ptr<mrpt::serialization::CSerializable>> queue_;
  bool closing_ = false;
  bool closed_ = false;
  std::string error_;
  uint64_t written_ = 0;
  std::thread thread_;
};

}  // namespace evermap::io::internal
