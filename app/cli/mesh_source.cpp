#include "app/cli/mesh_source.h"

#include <cstdio>

#include "app/cli/stream_code.h"
#include "core/io/io.h"
#include "core/streamcode/streamcode.h"

namespace ps::cli {

bool is_stream_file(const std::string& path) { return stream_format_from_extension(path).has_value(); }

SourceMesh load_any_mesh(const std::string& path) {
  if (is_stream_coded_file(path)) {
    MeshBuilder builder;
    StreamToMesh to_mesh(builder);
    decode_stream_code_file(path, to_mesh);
    return SourceMesh{builder.take(), "stream-coded", builder.warnings()};
  }
  if (is_stream_file(path)) {
    MeshBuilder builder;
    StreamToMesh to_mesh(builder);
    const StreamReadResult read = read_stream(path, to_mesh);
    return SourceMesh{builder.take(), std::string(stream_format_name(read.format)), builder.warnings()};
  }
  LoadedMesh loaded = load_mesh(path);
  return SourceMesh{std::move(loaded.mesh), std::string(format_name(loaded.format)), std::move(loaded.warnings)};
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

void stream_any_mesh(const std::string& path, StreamSink& out, bool keep_positions) {
  PrintWarnings sink(out);
  if (is_stream_coded_file(path)) {
    decode_stream_code_file(path, sink);
    return;
  }
  if (is_stream_file(path)) {
    read_stream(path, sink);
    return;
  }
  IndexedStreamer streamer(keep_positions);
  read_mesh(path, streamer.first_pass());
  read_mesh(path, streamer.second_pass(sink));
}

void print_warnings(const std::vector<std::string>& warnings) {
  for (const std::string& warning : warnings) std::fprintf(stderr, "polystream: warning: %s\n", warning.c_str());
}

}  // namespace ps::cli
