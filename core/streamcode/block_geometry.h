#pragma once
// Format version 6, mode 3 (quantized per block): a block's new positions are coded after its ops,
// predicted like core/geometry's in-core positions (geometry.h: WITHIN, ACROSS from several
// parallelograms with the encoder's selection, DELTA, NONE; the normal axis) over the block's
// faces and, across its edges that close open half-edges of earlier blocks, those earlier
// faces' triangles (their positions are known). Coding a position when the faces after it in
// its block are known gives it every parallelogram they make: a strip's vertex gets its FILL
// face's besides its ADD face's, a START corner the faces that later join it. Decoded events
// wait for the end of their block (memory: one block).
//
// Both sides build the same local problem from the connectivity alone, in the order the ops
// are coded: local ids 0, 1, ... for the block's new vertices (in order of appearance) and
// for the known positions it touches (an active vertex from an earlier block, an earlier face's
// across vertex, and the position coded last: NONE's reference), the block's faces in order,
// each preceded by the known triangles (across, from, to) of the earlier half-edges it closed.
// core/geometry's planner orders the new positions (faces in order, then the vertices in no
// face in order of appearance), and its GridCoder codes them with models that continue from
// block to block.

#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "core/coding/coding.h"
#include "core/geometry/grid_coder.h"
#include "core/streamcode/boundary.h"

namespace ps::streamcode {

class BlockGeometry {
 public:
  BlockGeometry(const geometry::GridTop& top, Boundary& boundary) : top_(top), boundary_(boundary) {}

  // A block begins: `last` is the position coded last before it (zero before the first).
  void begin(const Grid& last);
  // A vertex new in this block, now in boundary slot `slot` (kNone: a vertex no face uses, a
  // LONE op); the encoder knows its grid value, the decoder passes a placeholder until decode().
  void add_new(std::uint32_t slot, const Grid& g);
  // A face of the block, just added to the boundary (its corners' slots in coded order).
  void add_face(std::span<const std::uint32_t> slots);
  // New vertices and local corners so far (the encoder closes a block that grows too large).
  std::size_t new_vertices() const { return local_of_new_.size(); }
  std::size_t corners() const { return vertices_.size(); }

  // The block's new positions along the plan: the encoder codes them (`coded` is called after
  // each with its rule), the decoder decodes them (false: a corrector leaves the grid).
  void encode(RangeEncoder& encoder, geometry::GridCoder& coder,
              const std::function<void(geometry::Rule)>& coded = nullptr);
  bool decode(RangeDecoder& decoder, geometry::GridCoder& coder);
  // The decoder, after decode(): the boundary's positions of the block's new vertices that are
  // still active and the across positions of the half-edges the block made.
  void fill_boundary();

  // The new vertex with local id `local` (the order add_new saw them in) and the position
  // coded last (after encode / decode: the plan's last).
  Grid new_position(std::uint32_t n) const { return grid(q_[local_of_new_[n]]); }
  Grid last() const { return grid(q_[last_local_]); }

 private:
  std::uint32_t add_known(const Grid& g);
  std::uint32_t local(std::uint32_t slot);  // an active vertex's local id, given one if needed
  void add_local_face(std::span<const std::uint32_t> locals);
  static Grid grid(const std::array<std::uint32_t, 3>& q) {
    return {static_cast<std::int32_t>(q[0]), static_cast<std::int32_t>(q[1]), static_cast<std::int32_t>(q[2])};
  }
  // Plans the new positions (the encoder and the decoder make the same plan).
  void plan(const std::function<void(const geometry::PlannedVertex&)>& visit);

  geometry::GridTop top_;
  Boundary& boundary_;
  geometry::GridPoints q_;                   // per local id
  std::vector<std::uint8_t> known_;          // per local id
  std::vector<std::uint32_t> slot_of_;       // per local id: the new vertex's slot (kNone: known)
  std::vector<std::uint32_t> local_of_new_;  // the n-th new vertex's local id
  std::vector<std::uint32_t> offsets_{0}, vertices_;  // local faces
  std::uint32_t last_local_ = 0;
};

}  // namespace ps::streamcode
