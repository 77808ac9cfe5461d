#include "app/cli/mesh_source.h"

#include <cstdio>
#include <optional>

#include "app/cli/progress.h"
#include "app/cli/stream_code.h"
#include "core/io/io.h"
#include "core/streamcode/streamcode.h"

namespace ps::cli {

bool is_stream_file(const std::string& path) { return stream_format_from_extension(path).has_value(); }

SourceMesh load_any_mesh(const std::string& path, Progress* progress) {
  if (is_stream_coded_file(path) || is_stream_file(path)) {
    const bool coded = is_stream_coded_file(path);
    MeshBuilder builder;
    StreamToMesh to_mesh(builder);
    std::optional<StreamProgress> counted;
    if (progress) counted.emplace(to_mesh, *progress, coded ? "decoding" : "reading");
    StreamSink& target = counted ? static_cast<StreamSink&>(*counted) : to_mesh;
    std::string format = "stream-coded";
    if (coded) decode_stream_code_file(path, target);
    else format = std::string(stream_format_name(read_stream(path, target).format));
    return SourceMesh{builder.take(), format, builder.warnings()};
  }
  MeshBuilder builder;
  std::optional<MeshProgress> counted;
  if (progress) counted.emplace(builder, *progress, "reading");
  ReadResult read = read_mesh(path, counted ? static_cast<MeshSink&>(*counted) : builder);
  return SourceMesh{builder.take(), std::string(format_name(read.format)), std::move(read.warnings)};
}

namespace {

// Prints the reader's warnings (a 0-based OBJ, ...) as they pass on to the sink.
class PrintWarnings final : public StreamFilter {
 public:
  using StreamFilter::StreamFilter;
  void warning(const std::string& message) override {
    print_warnings({message});
    next().warning(message);
  }
};

}  // namespace

void stream_any_mesh(const std::string& path, StreamSink& out, bool keep_positions, Progress* progress) {
  PrintWarnings sink(out);
  if (is_stream_coded_file(path) || is_stream_file(path)) {
    const bool coded = is_stream_coded_file(path);
    std::optional<StreamProgress> counted;
    if (progress) counted.emplace(sink, *progress, coded ? "decoding" : "reading");
    StreamSink& target = counted ? static_cast<StreamSink&>(*counted) : sink;
    if (coded) decode_stream_code_file(path, target);
    else read_stream(path, target);
    return;
  }
  IndexedStreamer streamer(keep_positions);
  if (!progress) {
    read_mesh(path, streamer.first_pass());
    read_mesh(path, streamer.second_pass(sink));
    return;
  }
  MeshProgress first(streamer.first_pass(), *progress, "reading (pass 1 of 2)");
  read_mesh(path, first);
  MeshProgress second(streamer.second_pass(sink), *progress, "streaming (pass 2 of 2)");
  read_mesh(path, second);
}

void print_warnings(const std::vector<std::string>& warnings) {
  for (const std::string& warning : warnings) std::fprintf(stderr, "polystream: warning: %s\n", warning.c_str());
}

}  // namespace ps::cli
