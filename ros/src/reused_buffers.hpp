#pragma once
// Buffers the reader decodes into again once nobody holds them any more. With a new
// buffer for each chunk and each depth frame, page faults on fresh memory were about a
// sixth of the reading thread's time on a 250 MB bag (perf, on this 2-core VM).
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <vector>

namespace lvdot::ros1::detail {

// CV_16UC1 or CV_32FC1 images for depth frames (of decodedDepthType). A frame holds its
// image while the pipeline has it; the pool's own reference is then the only one left.
class DepthBuffers {
 public:
  // A rows × cols image of `type` nobody else holds (a new one when none is free), for
  // an image of `bytes` bytes of data. None (an empty cv::Mat) for a size the data cannot
  // fill at 2 bytes a pixel, or an empty size: a damaged header's size is refused by the
  // decoder, not allocated first.
  cv::Mat take(std::uint32_t rows, std::uint32_t cols, std::size_t bytes, int type) {
    if (rows == 0 || cols == 0 || std::uint64_t{rows} * cols > bytes / 2) return {};
    const int r = static_cast<int>(rows), c = static_cast<int>(cols);
    for (const cv::Mat& m : pool_)
      // An atomic read: the last other holder may have let go on another thread.
      if (m.rows == r && m.cols == c && m.type() == type && CV_XADD(&m.u->refcount, 0) == 1)
        return m;
    cv::Mat m(r, c, type);
    if (pool_.size() < kMost) pool_.push_back(m);
    return m;
  }

 private:
  // Beyond this many held at once (a pipeline that keeps frames), new ones are not kept.
  static constexpr std::size_t kMost = 64;
  std::vector<cv::Mat> pool_;
};

// Chunk buffers. Each one handed out has a control block of its own, so that a weak
// pointer to it (BagSource's count of live chunk bytes) expires when the last message in
// it is released; the buffer is then free again.
class ChunkBuffers {
 public:
  // A buffer of at least `size` bytes nobody else holds.
  std::shared_ptr<std::uint8_t[]> take(std::size_t size) {
    std::shared_ptr<Slot> slot;
    for (const std::shared_ptr<Slot>& s : pool_)
      if (!s->busy && s->size >= size) slot = s;
    if (!slot) {
      slot = std::make_shared<Slot>();
      slot->bytes.reset(new std::uint8_t[size]);  // not zero-filled: it is filled by its user
      slot->size = size;
      if (pool_.size() < kMost) pool_.push_back(slot);
    }
    slot->busy = true;
    // The deleter keeps the slot alive as long as the buffer is used, pool or no pool.
    return {slot->bytes.get(), [slot](std::uint8_t*) { slot->busy = false; }};
  }

 private:
  struct Slot {
    std::unique_ptr<std::uint8_t[]> bytes;
    std::size_t size = 0;
    std::atomic<bool> busy{false};
  };
  static constexpr std::size_t kMost = 64;
  std::vector<std::shared_ptr<Slot>> pool_;
};

}  // namespace lvdot::ros1::detail
