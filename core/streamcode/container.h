#pragma once
// The streaming-coded file's container (layout in streamcode.h): a header with its CRC-32,
// blocks of range-coded ops each with its length and CRC-32, and an end marker. Writing needs
// no lengths in advance; reading checks each block before its ops are decoded, so damage
// stops decoding at a block boundary with everything before it delivered.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/common/input.h"
#include "core/stream/stream.h"

namespace ps::streamcode {

// Version 6 adds mode 3 (mode 1's grid, each block's new positions coded at its end:
// block_geometry.h); modes 1 and 2 are coded as in version 5. Version 4 widens two contexts (the op's holds the previous edge symbol's class, the edge
// symbol's the face's op; models.h). Version 3 moved a face's corners to the newest end of the
// active order (boundary.h). Version 2 and 3 files (activation order; the narrow contexts)
// still decode.
inline constexpr std::uint16_t kVersion = 6, kOldestVersion = 2;
inline constexpr std::uint32_t kMaxBlockOps = 1u << 20;

struct FileHeader {
  std::uint16_t version = kVersion;
  bool floating = false;  // mode 2, the bounding-box-less float coding (no box); else mode 1 or 3
  bool block_positions = false;  // mode 3 (version 6): mode 1's grid, positions per block
  unsigned bits = 16;     // mode 1: 8..24; mode 2: 0 (lossless) or 8..24
  BoundingBox box;        // mode 1 only
  std::optional<std::uint64_t> vertices, faces;
  std::uint32_t faces_per_block = 8192;
  std::vector<std::string> comments;
};

std::vector<std::uint8_t> header_bytes(const FileHeader& header);
// Appends a block (ops > 0) or the end marker to `out`.
void append_block(std::vector<std::uint8_t>& out, std::uint32_t ops, std::span<const std::uint8_t> stream);
void append_end(std::vector<std::uint8_t>& out, std::uint64_t vertices, std::uint64_t faces);

struct Block {
  std::uint32_t ops = 0;
  std::span<const std::uint8_t> stream;
  std::uint64_t offset = 0;         // of the block's first byte (its op count)
  std::uint64_t stream_offset = 0;  // of the coded bytes
};

class BlockReader {
 public:
  // Reads and checks the header (ps::Error with byte offsets).
  BlockReader(std::span<const std::uint8_t> bytes, std::string source);
  const FileHeader& header() const { return header_; }
  const std::string& source() const { return cursor_.name(); }
  // The next block, checked (length, CRC-32); false after the end marker, which is checked too
  // and must be the last bytes of the file.
  bool next(Block& block);
  std::uint64_t end_vertices() const { return end_vertices_; }
  std::uint64_t end_faces() const { return end_faces_; }
  std::uint64_t offset() const { return cursor_.offset(); }

 private:
  std::span<const std::uint8_t> bytes_;
  BinaryCursor cursor_;
  FileHeader header_;
  std::uint64_t end_vertices_ = 0, end_faces_ = 0;
};

}  // namespace ps::streamcode
