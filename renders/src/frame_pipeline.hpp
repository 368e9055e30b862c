#pragma once
// Frames rendered by several threads, handed to one consumer (the encoder) in frame order.

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <mutex>
#include <vector>

namespace ow::renders {

/// Frame k belongs to producer k mod producers; each producer has two frame buffers, so it
/// renders its next frame while the consumer encodes the previous one. A producer's error (or
/// the consumer's stop()) ends every wait.
class FramePipeline {
 public:
  /// producers threads, frames of frame_bytes bytes.
  FramePipeline(int producers, std::size_t frame_bytes);

  /// Producer side: waits until frame k's buffer is free and returns it, or null once stopped.
  std::uint8_t* acquire(int k);
  /// Producer side: frame k is rendered into the buffer acquire(k) gave.
  void publish(int k);
  /// Producer side: stops the pipeline with the producer's exception (rethrown by next()).
  void fail(std::exception_ptr error);

  /// Consumer side: waits for frame k (in order, k = 0, 1, …) and returns its pixels; rethrows a
  /// producer's exception. Call done(k) when they have been used.
  const std::uint8_t* next(int k);
  void done(int k);
  /// Consumer side: stops the pipeline (producers' waits return null).
  void stop();

 private:
  struct Slot {
    std::vector<std::uint8_t> pixels;
    int frame = -1;      // frame the slot holds or is being rendered into; -1 free
    bool ready = false;  // rendered
  };
  Slot& slot(int k);

  int producers_;
  std::vector<Slot> slots_;  // 2 per producer
  std::mutex mutex_;
  std::condition_variable changed_;
  bool stopped_ = false;
  std::exception_ptr error_;
};

}  // namespace ow::renders
