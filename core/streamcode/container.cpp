// The streaming-coded file's container (streamcode.h, FILE FORMAT): header, blocks with their
// lengths and CRC-32s, end marker. A streamed file cannot know its section lengths in advance
// (the PSCM container's design), so every block carries its own.

#include "core/streamcode/container.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "core/common/crc32.h"
#include "core/common/error.h"

namespace ps::streamcode {
namespace {

constexpr char kMagic[4] = {'P', 'S', 'S', 'C'};
constexpr std::uint8_t kQuantized = 1, kFloating = 2, kBlockQuantized = 3;
constexpr std::uint64_t kUnknown = std::numeric_limits<std::uint64_t>::max();

template <typename T>
void put(std::vector<std::uint8_t>& out, T value) {
  const std::size_t at = out.size();
  out.resize(at + sizeof(T));
  std::memcpy(out.data() + at, &value, sizeof(T));  // little-endian hosts, as everywhere here
}

void put_crc_since(std::vector<std::uint8_t>& out, std::size_t from) {
  put(out, crc32(std::span<const std::uint8_t>(out.data() + from, out.size() - from)));
}

std::string hex(std::uint32_t value) {
  char text[11];
  std::snprintf(text, sizeof text, "0x%08x", value);
  return text;
}

}  // namespace

std::vector<std::uint8_t> header_bytes(const FileHeader& header) {
  std::vector<std::uint8_t> out(kMagic, kMagic + 4);
  put<std::uint16_t>(out, kVersion);
  put<std::uint8_t>(out, header.floating ? kFloating : header.block_positions ? kBlockQuantized : kQuantized);
  put<std::uint8_t>(out, static_cast<std::uint8_t>(header.bits));
  if (!header.floating) {
    for (const double x : header.box.min) put(out, x);
    for (const double x : header.box.max) put(out, x);
  }
  put<std::uint64_t>(out, header.vertices.value_or(kUnknown));
  put<std::uint64_t>(out, header.faces.value_or(kUnknown));
  put<std::uint32_t>(out, header.faces_per_block);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(header.comments.size()));
  for (const std::string& comment : header.comments) {
    put<std::uint32_t>(out, static_cast<std::uint32_t>(comment.size()));
    out.insert(out.end(), comment.begin(), comment.end());
  }
  put_crc_since(out, 0);
  return out;
}

void append_block(std::vector<std::uint8_t>& out, std::uint32_t ops, std::span<const std::uint8_t> stream) {
  const std::size_t from = out.size();
  put<std::uint32_t>(out, ops);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(stream.size()));
  out.insert(out.end(), stream.begin(), stream.end());
  put_crc_since(out, from);
}

void append_end(std::vector<std::uint8_t>& out, std::uint64_t vertices, std::uint64_t faces) {
  const std::size_t from = out.size();
  put<std::uint32_t>(out, 0);
  put<std::uint64_t>(out, vertices);
  put<std::uint64_t>(out, faces);
  put_crc_since(out, from);
}

BlockReader::BlockReader(std::span<const std::uint8_t> bytes, std::string name)
    : bytes_(bytes), cursor_(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), std::move(name)) {
  if (bytes.size() < 4 || std::memcmp(bytes.data(), kMagic, 4) != 0)
    cursor_.fail("not a streaming-coded mesh (expected the magic PSSC)");
  cursor_.skip(4, "the magic");
  const auto version = cursor_.read_le<std::uint16_t>("the version");
  if (version < kOldestVersion || version > kVersion)
    throw Error(source(), Location::byte(4), "unsupported streaming-coder version " + std::to_string(version) +
                                                      " (this build reads versions " + std::to_string(kOldestVersion) +
                                                      " to " + std::to_string(kVersion) + ")");
  header_.version = version;
  const std::uint64_t mode_at = cursor_.offset();
  const auto mode = cursor_.read_le<std::uint8_t>("the mode");
  if (mode != kQuantized && mode != kFloating && !(mode == kBlockQuantized && version >= 6))
    throw Error(source(), Location::byte(mode_at),
                "unknown position mode " + std::to_string(mode) +
                    (version >= 6 ? " (expected 1, quantized, 2, float, or 3, quantized per block)"
                                  : " (expected 1, quantized, or 2, float)"));
  header_.floating = mode == kFloating;
  header_.block_positions = mode == kBlockQuantized;
  const std::uint64_t bits_at = cursor_.offset();
  header_.bits = cursor_.read_le<std::uint8_t>("the quantization bits");
  if ((header_.bits < 8 && !(header_.floating && header_.bits == 0)) || header_.bits > 24)
    throw Error(source(), Location::byte(bits_at),
                std::string(header_.floating ? "float precision bits must be 0 (lossless) or 8..24, not "
                                             : "quantization bits must be 8..24, not ") +
                    std::to_string(header_.bits));
  if (!header_.floating) {
    const std::uint64_t box_at = cursor_.offset();
    for (double& x : header_.box.min) x = cursor_.read_le<double>("the bounding box");
    for (double& x : header_.box.max) x = cursor_.read_le<double>("the bounding box");
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(header_.box.min[k]) || !std::isfinite(header_.box.max[k]) || header_.box.min[k] > header_.box.max[k])
        throw Error(source(), Location::byte(box_at), "the bounding box must be finite with min <= max");
    // Finite corners can still be an infinite box (max - min overflows): its grid step would be
    // infinite and every position NaN.
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(header_.box.max[k] - header_.box.min[k]))
        throw Error(source(), Location::byte(box_at), "the bounding box's extent must be finite (max - min overflows)");
    // A longest side so small that its grid step underflows to 0 makes an empty axis 0 / 0.
    double longest = 0;
    for (int k = 0; k < 3; ++k) longest = std::max(longest, header_.box.max[k] - header_.box.min[k]);
    if (longest > 0 && longest / double((1u << header_.bits) - 1) == 0)
      throw Error(source(), Location::byte(box_at), "the bounding box is too small for its grid (the step underflows to 0)");
  }
  const auto vertices = cursor_.read_le<std::uint64_t>("the vertex count");
  const auto faces = cursor_.read_le<std::uint64_t>("the face count");
  if (vertices != kUnknown) header_.vertices = vertices;
  if (faces != kUnknown) header_.faces = faces;
  const std::uint64_t block_at = cursor_.offset();
  header_.faces_per_block = cursor_.read_le<std::uint32_t>("the faces per block");
  if (header_.faces_per_block == 0 || header_.faces_per_block > kMaxBlockOps)
    throw Error(source(), Location::byte(block_at), "faces per block must be 1.." + std::to_string(kMaxBlockOps));
  const auto comments = cursor_.read_le<std::uint32_t>("the comment count");
  if (comments > cursor_.remaining() / 4)
    cursor_.fail(std::to_string(comments) + " comments cannot fit in the " + std::to_string(cursor_.remaining()) +
                 " bytes left");
  for (std::uint32_t c = 0; c < comments; ++c) {
    const auto length = cursor_.read_le<std::uint32_t>("a comment's length");
    header_.comments.emplace_back(cursor_.take(length, "a comment"), length);
  }
  const std::uint64_t crc_at = cursor_.offset();
  const auto stored = cursor_.read_le<std::uint32_t>("the header's CRC-32");
  const std::uint32_t computed = crc32(bytes.first(crc_at));
  if (!crc_matches(stored, computed))
    throw Error(source(), Location::byte(crc_at),
                "damaged: the CRC-32 of the header is " + hex(stored) + ", its bytes give " + hex(computed));
}

bool BlockReader::next(Block& block) {
  block.offset = cursor_.offset();
  block.ops = cursor_.read_le<std::uint32_t>("the next block (the end marker is missing)");
  if (block.ops == 0) {
    end_vertices_ = cursor_.read_le<std::uint64_t>("the end marker");
    end_faces_ = cursor_.read_le<std::uint64_t>("the end marker");
    const std::uint64_t crc_at = cursor_.offset();
    const auto stored = cursor_.read_le<std::uint32_t>("the end marker's CRC-32");
    const std::uint32_t computed = crc32(bytes_.subspan(block.offset, crc_at - block.offset));
    if (!crc_matches(stored, computed))
      throw Error(source(), Location::byte(block.offset),
                  "damaged: the CRC-32 of the end marker is " + hex(stored) + ", its bytes give " + hex(computed));
    if (cursor_.remaining() != 0) cursor_.fail(std::to_string(cursor_.remaining()) + " bytes after the end marker");
    return false;
  }
  if (block.ops > kMaxBlockOps)
    throw Error(source(), Location::byte(block.offset),
                "a block of " + std::to_string(block.ops) + " ops (at most " + std::to_string(kMaxBlockOps) + ")");
  const auto length = cursor_.read_le<std::uint32_t>("the block's length");
  if (std::uint64_t(length) + 4 > cursor_.remaining())
    throw Error(source(), Location::byte(block.offset),
                "truncated: the block at byte " + std::to_string(block.offset) + " needs " + std::to_string(length + 4ull) +
                    " more bytes, found " + std::to_string(cursor_.remaining()));
  block.stream_offset = cursor_.offset();
  const char* at = cursor_.take(length, "the block's coded bytes");
  block.stream = {reinterpret_cast<const std::uint8_t*>(at), length};
  const std::uint64_t crc_at = cursor_.offset();
  const auto stored = cursor_.read_le<std::uint32_t>("the block's CRC-32");
  const std::uint32_t computed = crc32(bytes_.subspan(block.offset, crc_at - block.offset));
  if (!crc_matches(stored, computed))
    throw Error(source(), Location::byte(block.offset),
                "damaged: the CRC-32 of the block at byte " + std::to_string(block.offset) + " is " + hex(stored) +
                    ", its bytes give " + hex(computed));
  return true;
}

}  // namespace ps::streamcode
