#pragma once
// Streaming compression of streaming meshes (chapters-5-9 brief section 4, after Isenburg,
// Lindstrom & Snoeyink's SMC coder, SGP 2005): a StreamSink encoder that codes each face in
// stream order by how it touches the stream boundary, and a decoder that emits StreamSink
// events, so that both hold only the stream's active vertices (memory ~ the stream width).
//
// ---------------------------------------------------------------------------------------
// WHAT IS KEPT
//   - Faces in their exact order, each with its vertex cycle and orientation; a cycle may
//     start at another corner (the coder rotates it, as SMC does).
//   - Vertices are renumbered in order of first use: the decoder emits a vertex's event just
//     before the first face that uses it, new corners in the decoded cycle's order. A vertex no
//     face uses is kept at the point of its finalization (or at the end when never finalized).
//   - Finalization: a vertex finalized directly after a face that uses it is that face's
//     per-corner flag; a later finalization is an explicit operation at that point of the
//     face sequence. So the output is compact pre-order when the input is.
//   - Positions on a grid of 2^B - 1 steps over the header bounding box's longest side
//     (core/geometry's Quantization, Polystream convention): within half a step. Without a
//     header box (or with StreamCodeOptions::floating): float32 within 2^(floor(log2 L) - k) of
//     the input, L the decoded box's longest side (core/streamcode/positions.h), or bit-exact
//     float32 at 0 bits.
//   - Header comments, and the vertex and face counts when the input header declares them.
// Input must be pre-order (each vertex before the first face using it): post-order is an error.
// Faces have 3 to 65536 corners. Non-manifold, non-oriented and degenerate faces (a vertex
// twice) need no special case: active vertices are addressed by index.
//
// CODING (per operation; models in core/coding; see docs/streamcode.md for the walk-through)
//   op        START / ADD / JOIN / FILL (faces), LONE (a vertex no face used), FINALIZE (a late
//             finalization), in the context of the previous two ops and (version 4) the
//             previous edge symbol's class.
//   degree    n - 3 in the context of the previous face's degree (3, 4, 5+).
//   START     no face edge runs against a boundary half-edge. The cycle is rotated so that an
//             old corner (already active) comes first, after a new one; per corner an old/new
//             bit (context: corner 0/1/2+, previous bit); old corners are located.
//   ADD/JOIN/ the cycle is rotated so that c0 -> c1 runs against a boundary half-edge c1 -> c0
//   FILL      (and, when possible, c(n-1) -> c0 does not); that half-edge is located: c0 or c1
//             in the cache, or c0's active index (context: previous op, the previous edge
//             symbol's class and, version 4, the face's op), then the half-edge among those
//             ending at c0 / starting at c1 (uniform, only when there are several). c2 is
//             new (ADD), the origin of a boundary half-edge ending at c1 (FILL), or another old
//             vertex (JOIN).
//             Corners c3.. of polygons: ALONG / NEW / OLD per corner, in the same way.
//   locate    an old vertex: one of 16 cache slots (the most recently used active vertices,
//             newest first; SMC caches the previous triangle's three) or a miss and its index
//             in the active order (version 3: order of last use, each face's corners moved to
//             the newest end; version 2: order of activation): the bit width of its distance
//             from the newest end (adaptive, in the context of the op coding it and, version
//             4, the previous index's width),
//             then the bits below the leading one (uniform).
//   final     per distinct corner after the face: finalized now?, in the context (min(open
//             boundary half-edges at it, 3), min(use count, 14)).
//   positions new corners only, predicted on the grid: ADD's c2 by the parallelogram
//             c0 + c1 - across (across: the vertex before the matched half-edge's origin in its
//             face, the third corner of a triangle); a polygon's c2 after a matched edge by
//             2 c1 - across; later polygon corners by c(i) - c(i-1) + c(i-2); START corners
//             by delta from the previous corner, the first by the last coded position.
//             Correctors wrapped into each axis' range, coded by core/geometry's CorrectorCoder.
//             Version 5, lossy modes: core/geometry's NORMAL AXIS (geometry.h) for the
//             parallelograms, the plane of the triangle (c0, across, c1) for ADD (class ACROSS
//             from one) and of (c(i-1), c(i-2), c(i-3)) for later polygon corners (class WITHIN);
//             points are mode 1's grid integers, mode 2's codes at the current step clamped to
//             +-2^24. START, LONE and lossless positions keep x y z.
//   mode 3    (version 6, StreamCodeOptions::block_positions): mode 1's grid, but no position is
//             coded with its op. After a block's last op come the positions of every vertex new
//             in the block, in the order and with the rules of core/geometry's in-core plan
//             (geometry.h; revision 3: WITHIN, ACROSS from up to four parallelograms with the
//             encoder's selection, DELTA, NONE, the normal axis) over the block's faces, each
//             preceded by the triangles (across, from, to) of the earlier blocks' open
//             half-edges it closed; vertices in no face (LONE) after them in order of
//             appearance; NONE's reference the position coded last. The models carry over from
//             block to block (core/streamcode/block_geometry.h). The decoder holds a block's
//             events until its positions are decoded.
//
// ---------------------------------------------------------------------------------------
// FILE FORMAT (".pss" by convention; little-endian; version 6; version 5 files (modes 1 and 2,
// coded as version 6 codes them), version 4 files, without the normal axis, version 3 files,
// with the narrower op and edge contexts, and version 2 files, whose active order was also the
// order of activation, still decode; version 1, whose active indices shared one width model,
// is refused; nothing was released with it)
//   header   "PSSC", u16 version = 6 (2 to 5 read too), u8 mode = 1 (quantized), 2
//            (bounding-box-less float, core/streamcode/positions.h) or 3 (quantized, positions
//            per block; version 6), u8 bits (8..24; mode 2 also 0 = lossless float32),
//            modes 1 and 3: 6 x f64 bounding box (min xyz, max xyz), u64 vertex count, u64 face count
//            (UINT64_MAX = unknown), u32 faces per block (1..2^20), u32 comment count C,
//            C x (u32 length L, L bytes), u32 CRC-32 of all header bytes before it.
//   blocks   u32 op count K (1..2^20), u32 byte length L, L bytes of one range-coded stream
//            (core/coding; the models continue from block to block, the range coder restarts),
//            u32 CRC-32 of the block's 8 + L bytes before it. The encoder closes a block after
//            `faces per block` ops (a face with its finalization flags is one op), in mode 3
//            also once its faces hold more than 2^20 corners.
//   end      u32 0 (a block with no ops), u64 vertices, u64 faces (what the stream held), u32
//            CRC-32 of the 20 bytes before it.
// Decoding checks every block's CRC before decoding it and that its ops used exactly its bytes;
// a damaged or truncated block is a ps::Error naming the file and the block's byte offset,
// after every event of the blocks before it has been delivered. A file without the end
// marker is truncated.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/stream/stream.h"

namespace ps {

struct StreamCodeOptions {
  // Quantization bits 8..24: over the header's bounding box (mode 1), or, without a box (or
  // with `floating`), k bits relative to the running box (mode 2, the bounding-box-less float
  // coding; its guarantee is in core/streamcode/positions.h). 0: lossless float32 (mode 2).
  unsigned bits = 16;
  bool floating = false;               // mode 2 even when the header has a box
  // On the header box's grid: each block's new positions coded at the block's end (mode 3,
  // format version 6; core/streamcode/block_geometry.h), predicted from every parallelogram
  // the block's faces make: 3-12 % smaller files than at each vertex (mode 1), for 40-50 %
  // more decoding instructions and about twice the encoding time (docs/streamcode.md). Off by
  // default: the streaming coder's users decode large meshes, and mode 1 keeps SMC's speed.
  bool block_positions = false;
  bool breakdown = false;              // fill StreamCodeStats::bits (costs encoding time)
  std::uint32_t faces_per_block = 8192;  // ops per block (1..2^20)
};

// Where the coded bits went (with StreamCodeOptions::breakdown; the range coder's exact costs).
struct StreamCodeBits {
  double op = 0, degree = 0, old_flag = 0;  // op symbols, n - 3, START's old/new bits
  double edge = 0;                          // the matched half-edge's cache symbol
  double cache = 0, index = 0;              // an old vertex: cache slot or miss; active indices
  double candidates = 0;                    // which of several half-edges at a vertex
  double next = 0;                          // polygon corners after c2: along / new / old
  double final = 0;                         // finalization flags
  double none = 0, delta = 0, across = 0, within = 0;  // positions, by prediction
};

// What an encoder coded, with the range coder's exact costs.
struct StreamCodeStats {
  // The header's position mode: 1 quantized, 2 bounding-box-less float, 3 quantized per block.
  unsigned position_mode = 0;
  std::uint64_t vertices = 0, faces = 0, corners = 0;
  std::uint64_t start = 0, add = 0, join = 0, fill = 0, lone = 0, late_finalizations = 0;
  std::uint64_t cache_hits = 0, index_codes = 0;  // old vertices (and edges) located
  std::uint64_t blocks = 0, bytes = 0;            // bytes: the whole file
  std::uint64_t width = 0;                        // most active vertices at once
  double connectivity_bits = 0, geometry_bits = 0;
  StreamCodeBits bits;  // with StreamCodeOptions::breakdown
};

class StreamEncoder : public StreamSink {
 public:
  // Complete after end().
  virtual const StreamCodeStats& stats() const = 0;
};

// An encoder writing `path` atomically (the file appears at end()). A bounding box in the
// header passed to begin() must contain every position (ps::Error otherwise); without one the
// positions are coded in mode 2.
std::unique_ptr<StreamEncoder> open_stream_encoder(const std::string& path, const StreamCodeOptions& options = {});
// An encoder appending to `buffer` (complete after end(); `buffer` must outlive it).
std::unique_ptr<StreamEncoder> open_stream_encoder(std::vector<std::uint8_t>& buffer,
                                                   const StreamCodeOptions& options = {});

struct StreamDecodeResult {
  std::uint64_t vertices = 0, faces = 0;
  unsigned bits = 0;                         // 0: lossless float32
  bool floating = false;                     // mode 2 (float32 positions, no header box)
  std::optional<BoundingBox> bounding_box;   // mode 1's grid box
};

// Whether `bytes` start like a streaming-coded file (the magic).
bool is_stream_code(std::span<const std::uint8_t> bytes);

// Decodes into `sink` (begin ... end). `source` names the input in messages.
StreamDecodeResult decode_stream_code(std::span<const std::uint8_t> bytes, const std::string& source,
                                      StreamSink& sink);
// The same from a file, mapped and read once from start to end (pages released as it goes).
StreamDecodeResult decode_stream_code_file(const std::string& path, StreamSink& sink);

}  // namespace ps
