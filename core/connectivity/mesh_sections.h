#pragma once
// The parts of the connectivity stream around the traversal (internal header): how cut copies
// re-join (dissertation section 4.3), the set-aside faces, and the optional original order;
// plus the coder-specific traversal sections that turn a cut mesh into labels and back.
//
// Stream layout, one range-coded stream:
//   traversal section (coder-specific: component sizes, labels; Edgebreaker also dummy
//     vertices and fan diagonals)
//   stitching: a raw bit "the cut made copies"; if so, per decoded vertex an adaptive bit
//     (new position / earlier one) and for an earlier one its index, uniform in [0, n)
//   set-aside faces: count; per face its degree and positions (uniform in [0, positions))
//   order (only when the container says keeps_order): per position its input index, per face
//     its input index and the rotation of its cycle, uniform integers

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/coding/coding.h"
#include "core/common/error.h"
#include "core/connectivity/surface_complex.h"
#include "core/geometry/geometry.h"
#include "core/mesh/mesh.h"
#include "core/trace/trace.h"

namespace ps {
struct ConnectivityOptions;  // connectivity.h
}

namespace ps::connectivity {

struct FaceCycles {
  std::vector<std::uint32_t> offsets{0};
  std::vector<std::uint32_t> vertices;
  std::size_t count() const { return offsets.size() - 1; }
  void add(std::span<const std::uint32_t> cycle) {
    // One by one: cycles are short, and the copy call of a range insert costs more than this.
    for (const std::uint32_t v : cycle) vertices.push_back(v);
    offsets.push_back(static_cast<std::uint32_t>(vertices.size()));
  }
};

// Where a decoding error points: the source and the stream's offset in it.
struct StreamPlace {
  std::string source;
  std::uint64_t offset = 0;
};

// --- traversal sections ---------------------------------------------------------------------

struct TraversalNumbering {
  std::span<const std::uint32_t> vertices;  // cut vertex -> reported (original) vertex
  std::span<const std::uint32_t> faces;     // cut face -> reported (original) face
  std::uint32_t vertex_count = 0;           // reported vertices; Edgebreaker's dummies come after
};

struct EncodedTraversal {
  FaceCycles faces;                     // traversed faces in output order, cut vertices
  std::vector<std::uint32_t> cut_face;  // per output face: the cut mesh's face
  std::vector<std::uint32_t> rotation;  // per output face: where its first input corner is in the cycle
  TraceRecorder trace;                  // when requested: the encoder's steps, bits = 0
  std::vector<double> step_bits;        // per step: cumulative label bits
  std::vector<std::string> labels;      // per step: label name (for statistics)
  std::uint64_t components = 0, holes = 0, handles = 0, quad_grids = 0;
  std::uint64_t splits = 0, merges = 0;  // S labels; M labels (a boundary joins one on the stack)
  double label_bits = 0, polygon_bits = 0;
};

struct DecodedTraversal {
  FaceCycles faces;                 // traversed faces in output order, decoded cut vertices
  std::uint32_t cut_vertex_count = 0;
  std::uint32_t dummy_count = 0;    // Edgebreaker: the trace numbers dummies after the cut vertices
  TraceRecorder trace;              // when requested: decoder steps in these numbers
  std::vector<double> step_bits;    // cumulative, decoder order
};

struct TraversalLimits {
  std::uint64_t faces = 0, corners = 0;
};

// quad_grids: find rectangular quad grids and include them with QG labels (encoder order only).
// The traversal section of options.coder (encode_mesh and compression_order run the same one).
EncodedTraversal encode_traversal(RangeEncoder& encoder, const SurfaceComplex& complex,
                                  const ConnectivityOptions& options, std::uint64_t corners, bool trace,
                                  TraversalNumbering numbering);

EncodedTraversal encode_face_fixer(RangeEncoder& encoder, const SurfaceComplex& complex, bool decoder_order,
                                   bool trace, TraversalNumbering numbering, bool quad_grids, std::uint8_t revision);
DecodedTraversal decode_face_fixer(RangeDecoder& decoder, bool decoder_order, const TraversalLimits& limits,
                                   const StreamPlace& place, bool trace, std::uint8_t revision);

EncodedTraversal encode_edgebreaker(RangeEncoder& encoder, const SurfaceComplex& polygons, bool trace,
                                    TraversalNumbering numbering, std::uint8_t revision);
DecodedTraversal decode_edgebreaker(RangeDecoder& decoder, const TraversalLimits& limits, const StreamPlace& place,
                                    bool trace, std::uint8_t revision);

// --- stitching, set-aside faces, order --------------------------------------------------

// Numbers vertices by first reference along the cycles: returns the vertices in that order
// (canonical -> input vertex) and rewrites the cycles in canonical numbers.
std::vector<std::uint32_t> renumber_by_first_reference(FaceCycles& faces, std::uint32_t vertex_count);

// Reorders the positions no face references within decoded_to_input (decoded position -> input
// vertex) the way core/geometry codes them cheapest (free_position_order): encode_mesh and
// compression_order share it, so both give the same decoded order. No-op without such positions.
void sort_free_positions(const IndexedMesh& mesh, const GeometryOptions& options,
                         std::vector<std::uint32_t>& decoded_to_input);

// original_of[c]: the input position of decoded (canonical) cut vertex c. Returns the
// positions in decoded order (the new ones, in order of first appearance).
std::vector<std::uint32_t> write_stitching(RangeEncoder& encoder, std::span<const std::uint32_t> original_of,
                                           std::uint32_t position_count, bool has_copies);
// Per decoded cut vertex, its position index; `referenced` receives how many positions the
// traversed faces use (they come first).
std::vector<std::uint32_t> read_stitching(RangeDecoder& decoder, std::uint32_t cut_vertex_count,
                                          std::uint32_t position_count, std::uint32_t& referenced,
                                          const StreamPlace& place);

void write_set_aside(RangeEncoder& encoder, const FaceCycles& faces, std::uint32_t position_count);
FaceCycles read_set_aside(RangeDecoder& decoder, std::uint32_t position_count, std::uint64_t max_faces,
                          std::uint64_t max_corners, const StreamPlace& place);

struct Order {
  std::vector<std::uint32_t> position_original;  // decoded position -> input vertex
  std::vector<std::uint32_t> face_original;      // decoded face -> input face
  std::vector<std::uint32_t> face_rotation;      // input cycle starts at decoded cycle[rotation]
};
void write_order(RangeEncoder& encoder, const Order& order, const FaceCycles& faces);
Order read_order(RangeDecoder& decoder, std::uint32_t position_count, const FaceCycles& faces, const StreamPlace& place);

}  // namespace ps::connectivity
