#pragma once
// Progress of the long commands (reorder --out-of-core, encode/decode with the streaming coder,
// convert) as one line on stderr, redrawn in place: the phase, the percentage of its elements
// (or their count when the total is not known), and the time since the command started. Each
// finished phase keeps its last state on a line of its own, so a log shows every phase's end.
// Shown when stderr is a terminal or with --progress, never with --quiet. Only stderr is
// written, so `--json` output on stdout stays parseable.

#include <chrono>
#include <cstdint>
#include <string>

#include "core/mesh/mesh.h"
#include "core/stream/stream.h"

namespace CLI {
class App;
}

namespace ps::cli {

struct ProgressOptions {
  bool progress = false;  // --progress: show it even when stderr is not a terminal
  bool quiet = false;     // --quiet: never show it
};
// Adds --progress and --quiet (mutually exclusive) to a subcommand.
void add_progress_options(CLI::App& command, ProgressOptions& options);

class Progress {
 public:
  explicit Progress(const ProgressOptions& options);
  ~Progress();  // ends the line (finish())
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  bool enabled() const { return enabled_; }
  // `done` of `total` elements of `phase` (total 0: not known). Redraws at most ten times a
  // second, and always when the phase changes or completes (done == total).
  void update(const std::string& phase, std::uint64_t done, std::uint64_t total);
  // Ends the current line; nothing more is drawn until the next update.
  void finish();

 private:
  void draw();
  bool enabled_ = false;
  bool terminal_ = false;
  bool open_ = false;   // a line is drawn and not yet ended
  bool stale_ = false;  // the state changed since it was drawn
  std::string phase_;
  std::uint64_t done_ = 0, total_ = 0;
  std::chrono::steady_clock::time_point start_, last_draw_;
  std::size_t last_width_ = 0;
};

// Passes stream events on, telling `progress` how many faces of the header's count went by.
class StreamProgress final : public StreamFilter {
 public:
  StreamProgress(StreamSink& next, Progress& progress, std::string phase)
      : StreamFilter(next), progress_(&progress), phase_(std::move(phase)) {}
  void begin(const StreamHeader& header) override;
  void face(std::span<const StreamIndex> vertices) override;
  void end() override;

 private:
  Progress* progress_;
  std::string phase_;
  std::uint64_t faces_ = 0, total_ = 0;
};

// Passes mesh events on, telling `progress` how many vertices and faces of the header's counts
// went by (a reading pass over an indexed file).
class MeshProgress final : public MeshSink {
 public:
  MeshProgress(MeshSink& next, Progress& progress, std::string phase)
      : next_(&next), progress_(&progress), phase_(std::move(phase)) {}
  void begin(const MeshHeader& header) override;
  void vertex(const VertexRecord& vertex) override;
  void face(const FaceRecord& face) override;
  void texcoord(std::span<const double> components) override { next_->texcoord(components); }
  void normal(std::span<const double> components) override { next_->normal(components); }
  void group(const FaceGroup& group) override { next_->group(group); }
  void material_library(const std::string& name) override { next_->material_library(name); }
  void comment(const std::string& text) override { next_->comment(text); }
  void extra_element(const ExtraElement& element) override { next_->extra_element(element); }
  void warning(const std::string& message) override { next_->warning(message); }
  void end() override;
  void restart() override;

 private:
  void tick();
  MeshSink* next_;
  Progress* progress_;
  std::string phase_;
  std::uint64_t done_ = 0, total_ = 0;
};

}  // namespace ps::cli
