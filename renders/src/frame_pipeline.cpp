#include "frame_pipeline.hpp"

#include "ow/renders/render_error.hpp"

namespace ow::renders {

FramePipeline::FramePipeline(int producers, std::size_t frame_bytes)
    : producers_(producers), slots_(2 * static_cast<std::size_t>(producers)) {
  for (Slot& s : slots_) s.pixels.resize(frame_bytes);
}

FramePipeline::Slot& FramePipeline::slot(int k) {
  // producer k mod P, its (k / P)-th frame, alternating between its two buffers
  const int producer = k % producers_;
  const int turn = (k / producers_) % 2;
  return slots_[static_cast<std::size_t>(2 * producer + turn)];
}

std::uint8_t* FramePipeline::acquire(int k) {
  std::unique_lock lock(mutex_);
  Slot& s = slot(k);
  changed_.wait(lock, [&] { return stopped_ || s.frame == -1; });
  if (stopped_) return nullptr;
  s.frame = k;
  s.ready = false;
  return s.pixels.data();
}

void FramePipeline::publish(int k) {
  {
    std::lock_guard lock(mutex_);
    slot(k).ready = true;
  }
  changed_.notify_all();
}

void FramePipeline::fail(std::exception_ptr error) {
  {
    std::lock_guard lock(mutex_);
    if (!error_) error_ = std::move(error);
    stopped_ = true;
  }
  changed_.notify_all();
}

const std::uint8_t* FramePipeline::next(int k) {
  std::unique_lock lock(mutex_);
  Slot& s = slot(k);
  changed_.wait(lock, [&] { return stopped_ || (s.frame == k && s.ready); });
  if (error_) std::rethrow_exception(error_);
  if (stopped_) throw RenderError("FramePipeline: stopped before frame " + std::to_string(k));
  return s.pixels.data();
}

void FramePipeline::done(int k) {
  {
    std::lock_guard lock(mutex_);
    Slot& s = slot(k);
    s.frame = -1;
    s.ready = false;
  }
  changed_.notify_all();
}

void FramePipeline::stop() {
  {
    std::lock_guard lock(mutex_);
    stopped_ = true;
  }
  changed_.notify_all();
}

}  // namespace ow::renders
