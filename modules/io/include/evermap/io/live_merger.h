// Merges the observations of several sensor threads into one stream in
// time order, with a small reorder window (live operation, live_source.h).
//
// Each sensor thread pushes what its driver delivered, stamped with the
// observation's timestamp and its arrival time (a monotonic clock, in ns).
// An item is released once it has waited `window` since its arrival, in
// timestamp order over everything buffered (ties: arrival order). So two
// sensors whose observations reach the merger less than `window` apart come
// out in timestamp order; an item that arrives later than that after an item
// with a later timestamp was already released is still delivered (never
// dropped) and counted as late. rawlog-grabber's own merge (a timestamp map
// written half at a time every GRABBER_PERIOD_MS) has the same property with
// a window of about one period. Thread-safe.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "evermap/core/time.h"

namespace mrpt::serialization {
class CSerializable;
}

namespace evermap::io {

struct LiveItem {
  Ticks stamp = 0;          // the observation's (or action's) timestamp
  int64_t arrival_ns = 0;   // monotonic clock when the sensor thread got it
  size_t sensor = 0;        // index of the sensor that delivered it
  std::shared_ptr<mrpt::serialization::CSerializable> object;  // CObservation or CAction
};

class LiveMerger {
 public:
  explicit LiveMerger(int64_t window_ns) : window_ns_(window_ns) {}

  void Push(LiveItem item);
  // The items due at `now_ns` (all of them if `flush`), in release order.
  std::vector<LiveItem> PopReady(int64_t now_ns, bool flush);

  size_t buffered() const;
  uint64_t late() const;  // released with a timestamp before an earlier release

 private:
  const int64_t window_ns_;
  mutable std::mutex mutex_;
  std::multimap<std::pair<Ticks, uint64_t>, LiveItem> buffer_;  // (stamp, push order)
  uint64_t pushed_ = 0;
  uint64_t late_ = 0;
  bool released_any_ = false;
  Ticks last_released_ = 0;
};

}  // namespace evermap::io
