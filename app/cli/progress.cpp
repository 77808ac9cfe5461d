#include "app/cli/progress.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>

namespace ps::cli {

void add_progress_options(CLI::App& command, ProgressOptions& options) {
  CLI::Option* progress =
      command.add_flag("--progress", options.progress, "show progress on stderr even when it is not a terminal");
  command.add_flag("--quiet", options.quiet, "never show progress")->excludes(progress);
}

Progress::Progress(const ProgressOptions& options)
    : start_(std::chrono::steady_clock::now()), last_draw_(start_) {
  terminal_ = ::isatty(STDERR_FILENO) == 1;
  enabled_ = !options.quiet && (options.progress || terminal_);
}

Progress::~Progress() { finish(); }

void Progress::update(const std::string& phase, std::uint64_t done, std::uint64_t total) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const bool new_phase = phase != phase_;
  if (new_phase && open_) finish();  // the finished phase keeps its line
  const bool complete = total > 0 && done >= total && done_ < total;
  stale_ = stale_ || new_phase || done != done_ || total != total_;
  phase_ = phase;
  done_ = done;
  total_ = total;
  if (new_phase || complete || now - last_draw_ >= std::chrono::milliseconds(100)) {
    last_draw_ = now;
    draw();
  }
}

void Progress::draw() {
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  char line[256];
  if (total_ > 0) {
    const double percent = 100.0 * static_cast<double>(std::min(done_, total_)) / static_cast<double>(total_);
    std::snprintf(line, sizeof line, "%s: %5.1f%% of %llu, %.1f s", phase_.c_str(), percent,
                  static_cast<unsigned long long>(total_), seconds);
  } else {
    std::snprintf(line, sizeof line, "%s: %llu, %.1f s", phase_.c_str(), static_cast<unsigned long long>(done_),
                  seconds);
  }
  const std::string text(line);
  // Blanks over what is left of a longer previous state of the same line.
  const std::size_t pad = open_ && last_width_ > text.size() ? last_width_ - text.size() : 0;
  std::fprintf(stderr, "\r%s%*s", text.c_str(), static_cast<int>(pad), "");
  std::fflush(stderr);
  last_width_ = text.size();
  open_ = true;
  stale_ = false;
}

void Progress::finish() {
  if (!open_) return;
  if (stale_) draw();  // the latest state, not the one drawn up to 100 ms ago
  std::fputc('\n', stderr);
  std::fflush(stderr);
  open_ = false;
  last_width_ = 0;
}

void StreamProgress::begin(const StreamHeader& header) {
  total_ = header.face_count.value_or(0);
  faces_ = 0;
  progress_->update(phase_, 0, total_);
  next().begin(header);
}

void StreamProgress::face(std::span<const StreamIndex> vertices) {
  next().face(vertices);
  if ((++faces_ & 0xFFF) == 0) progress_->update(phase_, faces_, total_);
}

void StreamProgress::end() {
  next().end();
  progress_->update(phase_, faces_, total_ ? total_ : faces_);
  progress_->finish();
}

void MeshProgress::begin(const MeshHeader& header) {
  total_ = header.vertex_count && header.face_count ? *header.vertex_count + *header.face_count : 0;
  done_ = 0;
  progress_->update(phase_, 0, total_);
  next_->begin(header);
}

void MeshProgress::tick() {
  if ((++done_ & 0xFFF) == 0) progress_->update(phase_, done_, total_);
}

void MeshProgress::vertex(const VertexRecord& vertex) {
  next_->vertex(vertex);
  tick();
}

void MeshProgress::face(const FaceRecord& face) {
  next_->face(face);
  tick();
}

void MeshProgress::end() {
  next_->end();
  progress_->update(phase_, done_, total_ ? total_ : done_);
  progress_->finish();
}

void MeshProgress::restart() {
  done_ = 0;
  next_->restart();
}

}  // namespace ps::cli
