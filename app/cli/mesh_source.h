#pragma once
// The one place the CLI turns a file name into meshes or streams, whatever its format: indexed
// formats (OBJ, PLY, ...) through core/io, streaming formats (SMA, SMB) through core/stream,
// streaming-coded files (recognised by their magic) through core/streamcode's decoder.

#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/stream/stream.h"

namespace ps::cli {

class Progress;

bool is_stream_file(const std::string& path);

// The whole mesh in memory. Stream files give their vertices in stream order.
struct SourceMesh {
  IndexedMesh mesh;
  std::string format;
  std::vector<std::string> warnings;
};
SourceMesh load_any_mesh(const std::string& path, Progress* progress = nullptr);

// The file as a compact pre-order stream into `sink`: stream files as they are, indexed files
// interleaved in two reading passes that keep only a few bytes per vertex (positions are kept
// when `keep_positions`). With `progress`, each pass reports its phase there.
void stream_any_mesh(const std::string& path, StreamSink& sink, bool keep_positions, Progress* progress = nullptr);

// Prints warnings on stderr as "polystream: warning: ...".
void print_warnings(const std::vector<std::string>& warnings);

}  // namespace ps::cli
