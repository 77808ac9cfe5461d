#pragma once
// A stream filter for workers that stream a whole mesh in one pass (the layout diagram, the
// stream metrics): every few thousand faces it reports the share of faces streamed to its
// TaskControl and checks for a cancel request (TaskCancelled), so a stale render or an
// unwanted metrics pass stops within milliseconds instead of running to the end of a large
// mesh. BackgroundTask only checks between passes; this is the check inside one.

#include <QString>

#include <cstdint>

#include "core/stream/stream.h"
#include "widgets/background_task.h"

namespace ps::gui {

class CancellableStream final : public StreamFilter {
 public:
  // `faces`: how many the pass will stream (for the fraction); `text`: the progress line.
  CancellableStream(StreamSink& next, TaskControl& control, std::uint64_t faces, QString text)
      : StreamFilter(next), control_(&control), total_(faces), text_(std::move(text)) {}
  void face(std::span<const StreamIndex> vertices) override {
    if ((++faces_ & 4095u) == 0) checkpoint();
    next().face(vertices);
  }
  void end() override {
    checkpoint();
    next().end();
  }
  std::uint64_t faces() const { return faces_; }

 private:
  void checkpoint() {
    control_->report(total_ == 0 ? -1.0 : double(faces_) / double(total_), text_);
    control_->check();
  }

  TaskControl* control_;
  std::uint64_t total_;
  QString text_;
  std::uint64_t faces_ = 0;
};

}  // namespace ps::gui
