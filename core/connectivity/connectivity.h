#pragma once
// Connectivity coding of polygon meshes: degree coding with duality prediction (dissertation
// chapter 4, the default), Face Fixer (chapter 3, with the decoder-order variant of section
// 3.7) and Edgebreaker (section 2.5), for any IndexedMesh.
//
// What is coded. The mesh is first cut into an oriented manifold (core/halfedge: every
// non-manifold vertex split into one copy per fan, degenerate and duplicate faces set aside).
// The coder then traverses the cut mesh; after its labels the stream records, in the manner
// of section 4.3, how the cut copies re-join: for every vertex in decoded order whether it is
// a new position or one already decoded (and which). The set-aside faces follow explicitly,
// so nothing is lost: positions referenced by no face, degenerate and duplicate faces come
// back too. Only positions and faces are coded; everything else the mesh holds (properties,
// per-corner attributes, groups, extra elements, comments) travels raw and lossless in the
// attribute section of core/compress, written in decoded order.
//
// Decoded element order (without keep_order):
//  - faces: the traversed faces in traversal order (the order the encoder's labels include
//    them), then the set-aside faces in their input order;
//  - vertices: in order of first reference along those faces' cycles, then the positions no
//    traversed face references, in input order;
//  - each traversed face's cycle starts at the origin of the gate the encoder entered it
//    through (Face Fixer), at the start of its first triangle's gate edge after crossing
//    diagonals (Edgebreaker, see polygon_recovery.h), or at the first vertex of its widened
//    focus (degree coder, see degree_coder.h); orientation is kept.
// With keep_order the stream also holds the vertex and face permutations and each face's
// rotation, and decoding returns vertices, faces and cycles exactly as they were input.
//
// Positions are coded by core/geometry after the connectivity, in decoded vertex order along
// the decoded faces (the same for every connectivity coder): quantized to
// ConnectivityOptions::geometry.bits (default 12) and predicted within polygons, across edges
// and by deltas; or lossless (exact float32, float64 raw). The decoded mesh declares float32
// positions for lossless float32 and Draco-convention grids, float64 otherwise.

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/geometry/geometry.h"
#include "core/mesh/mesh.h"
#include "core/trace/trace.h"

namespace ps {

enum class ConnectivityCoder : std::uint8_t {
  face_fixer = 1,                // labels compressed in encoder order, order-3 (section 3.2)
  face_fixer_decoder_order = 2,  // labels in decoder order, bounded by its state (section 3.7)
  edgebreaker = 3,               // CLERS after fan triangulation (section 2.5)
  face_fixer_quad_grids = 4,     // face_fixer plus QG labels for greedy quad grids (section 3.3)
  degree = 5,                    // vertex and face degrees with duality prediction (chapter 4)
};
std::string_view connectivity_coder_name(ConnectivityCoder coder);  // "facefixer", ...
std::optional<ConnectivityCoder> connectivity_coder_from_name(std::string_view name);

// The connectivity stream's revision (the high four bits of the container's coder byte; files
// written before December 2026 have 0). Revision 1: the degree coder's and Face Fixer's binary
// decisions learn after every bit (core/coding/fast_bit_model.h) and the degree coder's face
// degrees are binarized like its vertex degrees; Edgebreaker's stream is the same in both.
// Revision 2: the Face Fixer (both orders) and Edgebreaker labels are coded by context mixing
// of orders 1 to 24 (core/coding/context_mixing.h); the degree coder is as in revision 1.
inline constexpr std::uint8_t kLatestConnectivityRevision = 2;

struct ConnectivityOptions {
  // Lossless geometry only: float32 rounds every coordinate to a float first, float64 stores
  // doubles raw, automatic picks float32 when every coordinate is exactly a float.
  enum class Positions : std::uint8_t { automatic, float32, float64 };
  // Degree coder only: where the focus goes after each face (sections 4.4 and 4.9). The
  // stream records it, so decoding needs no option.
  enum class Focus : std::uint8_t {
    current,           // stays at the exit focus (the original Touma-Gotsman traversal)
    zero_slot,         // the nearest boundary vertex with 0 slots, if any
    zero_or_one_slot,  // the nearest with 0 slots, else the nearest with 1 (Table 4.2's best)
    breadth_first,     // the oldest 0-slot vertex, else the oldest boundary vertex (4.9)
  };
  ConnectivityCoder coder = ConnectivityCoder::degree;  // the best rates on every shared mesh
  Focus focus = Focus::zero_or_one_slot;
  // Degree coder only: holes stop boundary growth (the section 4.9 hindsight) instead of being
  // included as marked large faces (4.1), so the vertices around a hole enter through real
  // faces. The stream records it (a header extension written only when the mesh has holes),
  // so decoding needs no option; without holes the stream is the same either way.
  bool seal_holes = false;
  bool keep_order = false;
  Positions positions = Positions::automatic;
  GeometryOptions geometry;  // quantized to 12 bits unless lossless
  // Older revisions are written only to freeze their bitstreams in tests.
  std::uint8_t revision = kLatestConnectivityRevision;
};

// The coded result: what a file stores.
struct CodedMesh {
  ConnectivityCoder coder = ConnectivityCoder::face_fixer;
  std::uint8_t revision = kLatestConnectivityRevision;  // of the connectivity stream
  bool keeps_order = false;
  ScalarType position_type = ScalarType::float32;  // the decoded mesh's: float32 or float64
  std::uint32_t vertex_count = 0;                  // positions
  std::uint32_t face_count = 0;                    // all faces, set-aside ones included
  std::uint64_t corner_count = 0;
  std::vector<std::uint8_t> connectivity;          // one range-coded stream
  CodedGeometry geometry;                          // positions (core/geometry), decoded order
  std::vector<std::uint8_t> attributes;            // core/compress section; empty: none
  bool operator==(const CodedMesh&) const = default;
};

// What encoding measured. Bits are exact range-coder costs (RangeEncoder::bits_spent).
struct ConnectivityStats {
  std::uint64_t vertices = 0, faces = 0, corners = 0;
  std::uint64_t components = 0, holes = 0, handles = 0, quad_grids = 0;
  std::uint64_t splits = 0, merges = 0;  // boundary splits; merges (one per handle)
  std::uint64_t cut_copies = 0;        // vertex copies the non-manifold cut made
  std::uint64_t set_aside_faces = 0;   // degenerate and duplicate faces
  std::uint64_t labels = 0;
  std::map<std::string, std::uint64_t> label_counts;
  double label_bits = 0;     // the traversal's labels and their integers
  double polygon_bits = 0;   // Edgebreaker: dummy vertices and fan diagonals
  double stitch_bits = 0;    // how cut copies re-join
  double other_bits = 0;     // set-aside faces, counts
  double order_bits = 0;     // keep_order permutations
  std::uint64_t connectivity_bytes = 0;
  GeometryStats geometry;  // prediction rules and the geometry section's bits
  std::uint64_t attribute_bytes = 0;  // the raw attribute section (core/compress)
  // The dissertation's measure (Tables 3.2, 3.3): label bits per vertex.
  double label_bits_per_vertex() const { return vertices ? label_bits / double(vertices) : 0.0; }
  double total_bits_per_vertex() const { return vertices ? 8.0 * double(connectivity_bytes) / double(vertices) : 0.0; }
};

// Encodes positions and faces. The trace, when given, receives the traversal's steps in the
// input's vertex and face numbering with cumulative label bits. Throws ps::Error for a face
// that references a missing vertex or counts beyond 32 bits.
CodedMesh encode_mesh(const IndexedMesh& mesh, const ConnectivityOptions& options = {}, TraceObserver* trace = nullptr,
                      ConnectivityStats* stats = nullptr);

// The most corners a coded mesh may declare per byte of its coded sections (decode_mesh refuses
// more before decoding: a bound on the work and memory a small file can ask for).
inline constexpr std::uint64_t kMaxCornersPerByte = 16384;

// Decodes; `source` names the input in errors. Hostile input ends in ps::Error (naming the byte
// offset in the connectivity stream where decoding failed; in the geometry stream, the offset
// in the container write_coded_mesh makes), never a crash or a hang. The
// trace receives the decoder's steps in the returned mesh's numbering.
IndexedMesh decode_mesh(const CodedMesh& coded, const std::string& source = {}, TraceObserver* trace = nullptr);

// The coder's compression order (dissertation chapter 9: a connectivity coder's traversal is
// a layout of its own): which input element each decoded element is, for decode_mesh without
// keep_order. faces[i] is the input face of decoded face i (traversed faces, then the set-aside
// ones in input order); vertices[j] the input vertex of decoded vertex j (first reference along
// the decoded cycles, then the others in input order, except that those no face references
// swap places among themselves to be sorted by the decoded index of their nearest referenced
// position when quantized: core/geometry's free_position_order); rotations[i] where face
// i's input first corner is in its decoded cycle (decoded cycle[(k + rotations[i]) % n] is input
// corner k). Runs the same traversal as encode_mesh (options.keep_order does not matter; the
// positions and options.geometry only order the unreferenced vertices) without keeping its
// bits. Throws as encode_mesh does.
struct CompressionOrder {
  std::vector<std::uint32_t> faces;
  std::vector<std::uint32_t> vertices;
  std::vector<std::uint32_t> rotations;
};
CompressionOrder compression_order(const IndexedMesh& mesh, const ConnectivityOptions& options = {});

// A self-describing byte container for a CodedMesh, version 3. Little-endian:
//   "PSCM", u16 version, u8 coder (low 4 bits; high 4 bits: the connectivity revision), u8 flags (1: keeps order, 2: float64 positions),
//   u32 vertex count, u32 face count, u64 corner count, u64 connectivity bytes, u64 geometry
//   section bytes, u64 attribute bytes, u32 CRC-32 of the 48 bytes so far
//   (core/common/crc32.h); then the connectivity bytes, the geometry section (core/geometry/
//   geometry.h: mode, quantization bits, convention and bounding box, then its stream) and
//   the attribute section (core/compress/compress.h), each block followed by the u32 CRC-32
//   of its bytes.
// Version 2 (still read) had a 40-byte header without attribute size and CRC-32s, and neither
// attributes nor checksums. Version 1 (raw positions) is no longer read.
inline constexpr std::size_t kCodedMeshHeaderSize = 52;
std::vector<std::uint8_t> write_coded_mesh(const CodedMesh& coded);
// Validates every size against the bytes present before allocating, and every CRC-32.
CodedMesh read_coded_mesh(std::span<const std::uint8_t> bytes, const std::string& source = {});
// Where write_coded_mesh puts the geometry and the attribute block (decode_mesh names file
// offsets with them).
std::uint64_t coded_mesh_geometry_offset(const CodedMesh& coded);
std::uint64_t coded_mesh_attributes_offset(const CodedMesh& coded);

}  // namespace ps
