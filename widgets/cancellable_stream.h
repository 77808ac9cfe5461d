#pragma once
// A stream filter for the layout view's workers: counts the faces that went through (for a
// progress bar, read from the UI thread) and, every few thousand faces, checks a cancel flag
// and throws StreamCancelled when it is set, so a stale render or an unwanted metrics pass
// stops within milliseconds instead of running to the end of a large mesh.

#include <atomic>
#include <cstdint>
#include <exception>

#include "core/stream/stream.h"

namespace ps::gui {

class StreamCancelled : public std::exception {
 public:
  const char* what() const noexcept override { return "cancelled"; }
};

// What a worker and the UI thread share.
struct StreamProgress {
  std::atomic<bool> cancel{false};
  std::atomic<std::uint64_t> faces{0};
};

class CancellableStream final : public StreamFilter {
 public:
  CancellableStream(StreamSink& next, StreamProgress& progress) : StreamFilter(next), progress_(&progress) {}
  void face(std::span<const StreamIndex> vertices) override {
    if ((++faces_ & 4095u) == 0) {
      progress_->faces.store(faces_, std::memory_order_relaxed);
      if (progress_->cancel.load(std::memory_order_relaxed)) throw StreamCancelled();
    }
    next().face(vertices);
  }
  void end() override {
    if (progress_->cancel.load(std::memory_order_relaxed)) throw StreamCancelled();
    progress_->faces.store(faces_, std::memory_order_relaxed);
    next().end();
  }

 private:
  StreamProgress* progress_;
  std::uint64_t faces_ = 0;
};

}  // namespace ps::gui
