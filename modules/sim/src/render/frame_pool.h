// A cv::MatAllocator that recycles the pixel buffers of rendered frames.
//
// Each frame is a fresh ~0.2-1 MB cv::Mat; with the plain allocator glibc
// returns it to the system when the caller drops it and the next frame
// page-faults on first touch of every 4 KB page (~15 % of an RGB-D frame).
// The pool keeps up to kMaxFree released buffers and hands one of the exact
// byte size back out. Thread-safe; the process-wide instance is never
// destroyed, so frames may outlive every Renderer (and static Mats are safe).
#pragma once

#include <opencv2/core/mat.hpp>

namespace evermap::sim::render {

// The allocator to set on a cv::Mat (mat.allocator = FramePool()) before
// create(). The returned Mat behaves like any other (copy, release, clone).
cv::MatAllocator* FramePool();

}  // namespace evermap::sim::render
