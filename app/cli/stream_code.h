#pragma once
// `encode --coder stream` and `decode` of streaming-coded files (core/streamcode): the input is
// read incrementally (SMA/SMB directly, OBJ/PLY through the two-pass interleaving) and the
// output written incrementally (SMA/SMB; other formats through the in-core builder).

#include <nlohmann/json.hpp>
#include <string>

#include "app/cli/progress.h"
#include "core/streamcode/streamcode.h"

namespace ps::cli {

struct StreamEncodeRequest {
  std::string input, output;
  unsigned bits = 12;
  bool json = false;
  ProgressOptions progress;
  // --out-of-core: the file's own face order through core/reorder's out-of-core passes
  // (temporary files, memory bounded by `memory` plus the coder's stream width) instead of the
  // two in-core reading passes (which hold the positions: 24 bytes per vertex).
  bool out_of_core = false;
  std::string memory = "256M", temp_dir;
  // --block-positions: each block's positions at its end (mode 3) instead of at each vertex.
  bool block_positions = false;
};
int encode_streaming(const StreamEncodeRequest& request);

// Whether `path` starts with the streaming coder's magic.
bool is_stream_coded_file(const std::string& path);
// Whether `path` names a streaming-coded output (".pss", any case).
bool has_stream_code_extension(const std::string& path);
int decode_streaming(const std::string& input, const std::string& output, const ProgressOptions& progress = {});

// What an encoder coded, as `encode --coder stream --json` reports it (also under "coded" in
// `reorder ... OUT.pss --json`); `seconds` is the time the encoding ran.
// "the streaming coder (.pss)": how warnings about what it cannot store name it.
inline constexpr const char* kStreamCoderName = "the streaming coder (.pss)";

nlohmann::ordered_json stream_code_json(const StreamCodeStats& stats, unsigned bits, double seconds);
// The same in one line: "N vertices, F faces, connectivity C bpv, geometry G bpv (B bits), ...".
std::string stream_code_text(const StreamCodeStats& stats, unsigned bits);

}  // namespace ps::cli
