#pragma once
// `encode --coder stream` and `decode` of streaming-coded files (core/streamcode): the input is
// read incrementally (SMA/SMB directly, OBJ/PLY through the two-pass interleaving) and the
// output written incrementally (SMA/SMB; other formats through the in-core builder).

#include <string>

namespace ps::cli {

struct StreamEncodeRequest {
  std::string input, output;
  unsigned bits = 12;
  bool json = false;
};
int encode_streaming(const StreamEncodeRequest& request);

// Whether `path` starts with the streaming coder's magic.
bool is_stream_coded_file(const std::string& path);
int decode_streaming(const std::string& input, const std::string& output);

}  // namespace ps::cli
