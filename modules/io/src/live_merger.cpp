#include "evermap/io/live_merger.h"

namespace evermap::io {

void LiveMerger::Push(LiveItem item) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto key = std::make_pair(item.stamp, pushed_++);
  buffer_.emplace(key, std::move(item));
}

std::vector<LiveItem> LiveMerger::PopReady(int64_t now_ns, bool flush) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<LiveItem> out;
  while (!buffer_.empty()) {
    auto first = buffer_.begin();
    if (!flush && first->second.arrival_ns + window_ns_ > now_ns) break;
    if (released_any_ && first->second.stamp < last_released_) ++late_;
    if (!released_any_ || first->second.stamp > last_released_) last_released_ = first->second.stamp;
    released_any_ = true;
    out.push_back(std::move(first->second));
    buffer_.erase(first);
  }
  return out;
}

size_t LiveMerger::buffered() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return buffer_.size();
}

uint64_t LiveMerger::late() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return late_;
}

}  // namespace evermap::io
