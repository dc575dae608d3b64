#include "render/frame_pool.h"

#include <cstddef>
#include <mutex>
#include <vector>

#include <opencv2/core.hpp>

namespace evermap::sim::render {
namespace {

class PoolAllocator final : public cv::MatAllocator {
 public:
  cv::UMatData* allocate(int dims, const int* sizes, int type, void* data0, std::size_t* step,
                         cv::AccessFlag /*flags*/, cv::UMatUsageFlags /*usage*/) const override {
    std::size_t total = CV_ELEM_SIZE(type);
    for (int i = dims - 1; i >= 0; --i) {
      if (step != nullptr) {
        if (data0 != nullptr && step[i] != cv::Mat::AUTO_STEP) {
          total = step[i];
        } else {
          step[i] = total;
        }
      }
      total *= static_cast<std::size_t>(sizes[i]);
    }
    auto* u = new cv::UMatData(this);
    u->size = total;
    if (data0 != nullptr) {
      u->data = u->origdata = static_cast<uchar*>(data0);
      u->flags |= cv::UMatData::USER_ALLOCATED;
      return u;
    }
    uchar* data = nullptr;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      for (std::size_t i = 0; i < free_.size(); ++i) {
        if (free_[i].size == total) {
          data = free_[i].data;
          free_.erase(free_.begin() + static_cast<std::ptrdiff_t>(i));
          break;
        }
      }
    }
    if (data == nullptr) data = static_cast<uchar*>(cv::fastMalloc(total));
    u->data = u->origdata = data;
    return u;
  }

  bool allocate(cv::UMatData* u, cv::AccessFlag /*flags*/, cv::UMatUsageFlags /*usage*/) const override {
    return u != nullptr;
  }

  void deallocate(cv::UMatData* u) const override {
    if (u == nullptr) return;
    CV_Assert(u->urefcount == 0);
    CV_Assert(u->refcount == 0);
    if (!(u->flags & cv::UMatData::USER_ALLOCATED)) {
      uchar* evict = nullptr;
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        if (free_.size() >= kMaxFree) {
          evict = free_.front().data;
          free_.erase(free_.begin());
        }
        free_.push_back({u->origdata, u->size});
      }
      if (evict != nullptr) cv::fastFree(evict);
      u->origdata = nullptr;
    }
    delete u;
  }

 private:
  static constexpr std::size_t kMaxFree = 8;
  struct Buffer {
    uchar* data;
    std::size_t size;
  };
  mutable std::mutex mutex_;
  mutable std::vector<Buffer> free_;
};

}  // namespace

cv::MatAllocator* FramePool() {
  static auto* const pool = new PoolAllocator();  // never destroyed: frames may outlive statics
  return pool;
}

}  // namespace evermap::sim::render
