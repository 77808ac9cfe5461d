#pragma once
// Geometry coding: positions quantized and predicted along the decoded faces, correctors
// range-coded (dissertation section 5.1; Isenburg & Alliez 2002, "Compressing polygon mesh
// geometry with parallelogram prediction"; the quantizer and corrector coder of the SGP 2005
// streaming coder, chapters-5-9 brief sections 4.3 and 4.4).
//
// QUANTIZATION (GeometryOptions::lossless == false). The bounding box of all positions is
// recorded (min and max per axis, as doubles). L = the longest side (max over axes of
// max - min; L = 1 when every position is the same point). The grid has 2^B - 1 equal steps
// over L, the same step on every axis, and its points are the CORNERS of the cells: grid
// value q on axis k decodes to min_k + q * step, q in [0, Q_k], so min and the longest side's
// max are grid points. Q_k is the grid value of max_k. Two conventions, both that grid:
//   - polystream: double arithmetic. step = L / (2^B - 1); q = the grid value nearest to the
//     input (ties away from min); decoded = min_k + q * step, a double. Every decoded
//     coordinate is within step / 2 of the input, up to the rounding of that double
//     expression (a few units in the last place of the box's coordinates). The decoded mesh
//     declares float64 positions (the grid values are not floats).
//   - draco: Draco 1.5's AttributeQuantizationTransform, float32 arithmetic, so that the same
//     bits mean the same grid in comparisons: min_k and max_k are the floats of the input's
//     box, range = the float L (1 when 0), q = floor((x - min_k) * ((2^B - 1) / range) + 0.5)
//     and decoded = q * (range / (2^B - 1)) + min_k, all in float. The error bound is
//     step / 2 plus float rounding (about 2^-24 of the box's coordinates). Inputs must be
//     floats (float32 positions); decoded positions are float32.
// B is 8..24; the default is 12. Quantization needs finite coordinates.
//
// PREDICTION, in decoded order and independent of the connectivity coder: the faces are
// walked in order, then the positions no face references; a vertex is coded when first
// referenced. The connectivity is known before any position, so a rule may use any face
// around the vertex, not only the faces walked so far. Inside a face the next vertex coded is
// the undecoded one with the best rule, then the most predictions (ties: the first in the
// face's cycle after the vertex coded last); faces of more than 32 corners are coded in cycle
// order from the first undecoded corner after a decoded one (bounded work):
//   WITHIN  a face around it (degree n >= 4) has three consecutive decoded corners p1, p2, p3
//           next to it (p1 the nearest): the polygonal parallelogram inside that face,
//           p1 + c_n (p1 - p2) - (p2 - p3), c_n = 2 cos(2 pi / n) (exact for a regular n-gon;
//           c_4 = 0 is the plain parallelogram p1 - p2 + p3 of a quad), c_n in 16-bit fixed
//           point from a fixed table (the same on every platform).
//   ACROSS  no within prediction, but a face around it has two decoded corners next to it
//           (near, then far) and another face has the edge far-near with its other neighbour
//           x of far decoded: Touma-Gotsman's parallelogram far + near - x.
//   DELTA   neither, but a corner of the walked face is decoded: its neighbour before, else
//           after, else the first decoded corner of the cycle.
//   NONE    nothing of the face is decoded (a component's start) or the vertex is in no face:
//           the previously coded position (the grid origin for the very first).
//   NEAR    (revision 2, quantized) a position in no face: a position coded before it, which
//           the encoder names (its nearest position that is in a face). Each free position
//           starts with an adaptive bit: NEAR, or NONE as above. NEAR's reference r is coded as
//           z = zigzag(r - r') (r' the previous NEAR reference, 0 at first; zigzag(x) = 2x for
//           x >= 0, -2x - 1 below): the bit width of z (adaptive, 34 symbols), then the bits
//           below its leading one, raw. r must be a position decoded before (damaged input
//           otherwise). The prediction is r's grid value; NEAR has its own corrector models.
//           Encoders use NEAR where its estimated cost (widths of z and of the correctors) is
//           below NONE's, and order the free positions by their nearest referenced position
//           (free_position_order) so that z is small.
// WITHIN and ACROSS average every prediction of their kind found (at most 4, faces in order;
// only the first 256 faces around a vertex are looked at, for bounded work). SELECTION
// (quantized mode; after Draco's constrained multi-parallelogram): when an ACROSS vertex has
// two or more parallelograms whose own predictions differ by 8 grid steps or more on some
// axis (spread 5 below: a crease or a skewed triangulation between them), the encoder picks
// the subset to average, the one whose correctors have the fewest bits in all (sum of their
// magnitudes' bit widths; ties: more candidates, then the larger mask), and codes it before
// the correctors as mask - 1 (bit c: candidate c) in an adaptive model per candidate count.
// Revision 3 selects for WITHIN too: a vertex with two or more polygonal parallelograms whose
// own predictions differ by 4 grid steps or more on some axis (max - min of the candidates),
// its masks in models of their own. Quantized predictions are integers clamped into the grid; the corrector (actual -
// prediction) is wrapped into the axis' range [-(Q_k + 1) / 2, ...] modulo Q_k + 1.
//
// CORRECTORS (coded with core/coding's adaptive range coder), x then y then z per position:
// one set of models per rule, axis, spread and context. The SPREAD of an axis says how much
// the averaged predictions disagreed (parallelograms that disagree predict poorly): 0 for
// one prediction and for every rule but ACROSS, else 1 + the bit width of max - min of the
// candidates' own predictions on that axis (integers on the grid; counts of floats between
// them in lossless mode), at most 5. With a spread above 0 the context is 1; otherwise x has
// one context (0) and y and z three, chosen by the bit widths of this position's earlier
// correctors against their running average per rule (16 * (mean width - average) below -24,
// within +-24, above 24; the average moves 1/8 of the way after each position, integer
// arithmetic). A corrector d in [-15, 15] is one symbol of a
// 32-symbol adaptive alphabet; otherwise symbol 31 (escape), then |d| - 16 as: its bit width
// w (adaptive: the high bits), up to three bits below its leading one (adaptive, per w), the
// remaining low bits raw, and the sign (adaptive).
//
// NORMAL AXIS (revision 3, quantized, with WITHIN selection above). For a WITHIN or ACROSS position, S = the sum over its
// candidates of the triangle normals (p1 - p2) x (p3 - p2) (exact grid integers; zero ones
// skipped, each negated where its dot product with the first non-zero one is negative). The
// normal axis c is the largest |S_c| (ties: the lower axis); with S = 0 nothing changes. N is
// S with its components' magnitudes shifted right by the same amount until all are below
// 2^22 (truncating; signs kept). Otherwise the
// correctors are coded in the order a, b, c (a < b the other two), the models, spreads and
// contexts of the first, second and third slot applying to them in that order. Per class
// (WITHIN; ACROSS with one candidate; ACROSS with several; NEAR) both sides keep two running bit
// widths W_plain, W_pred of c's corrector d_c and of d_c - t, where
// t = floor((2 m + N_c') / (2 N_c')), m = -(N_a d_a' + N_b d_b') (negated both with N_c when
// N_c < 0, N_c' = |N_c|; d' = d clamped to +-2^24; t clamped to +-2^24): the in-plane
// prediction of d_c. When W_pred < W_plain the third slot codes d_c - t, else d_c. After each
// such position W += (16 * bit width - W) / 16 (integers, 1/16 bits, starting at 0). Encoders
// write revision 3 when it is smaller than revision 1 or 2 of the same positions.
// A NEAR position's offset is coded the same way (class NEAR, its own pair of widths), its S
// the sum over the first 16 corners of its reference r in face order (faces of three or more
// corners) of the normals (previous corner - r) x (next corner - r); a reference in no face
// has none.
//
// LOSSLESS (GeometryOptions::lossless). Float32 positions (every coordinate exactly a float):
// the same rules predict in floating point (double arithmetic on the decoded floats, rounded
// to float); the float bits of actual and prediction are mapped to integers in the floats'
// order (so the difference counts representable floats between them) and that difference,
// modulo 2^32, is the corrector. Bit-exact, signed zeros, infinities and NaN payloads
// included. Float64 positions (OBJ text): stored raw, 8 bytes per coordinate in decoded order
// (documented fallback; no prediction).
//
// SECTION BYTES (one section of the PSCM container, version 2; little-endian):
//   u8 mode (low 4 bits: 1 quantized, 2 lossless float32, 3 raw float64; high 4 bits: the
//      corrector contexts' revision, 0 without spreads (files written before December 2026),
//      1 as described above without NEAR, 2 with NEAR (quantized only), 3 with NEAR and the
//      normal axis (quantized only); encoders write 3 where it is smaller, else 2 when some
//      position is in no face and 1 otherwise, where the two are the same bytes; always 0 for
//      raw float64);
//   quantized only: u8 bits, u8 convention (1 polystream, 2 draco), 6 x f64 (min xyz, max xyz);
//   then the range-coded correctors (modes 1, 2) or the raw doubles (mode 3) to the end.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace ps {

enum class QuantizationConvention : std::uint8_t { polystream = 1, draco = 2 };

struct GeometryOptions {
  bool lossless = false;
  unsigned bits = 12;  // 8..24, quantized only
  QuantizationConvention convention = QuantizationConvention::polystream;
  // Revision 3's normal axis where it is smaller; false writes revision 1 or 2 only (the
  // bytes decoders from before December 24, 2026 read).
  bool normal_axis = true;
};

// The grid of one quantized geometry section (see above).
struct Quantization {
  static constexpr unsigned kMinBits = 8, kMaxBits = 24;
  unsigned bits = 12;
  QuantizationConvention convention = QuantizationConvention::polystream;
  std::array<double, 3> min{}, max{};

  // The box of `positions` (for draco: rounded to floats). Throws ps::Error for a non-finite
  // coordinate or bits outside 8..24.
  static Quantization fit(std::span<const std::array<double, 3>> positions, unsigned bits,
                          QuantizationConvention convention);
  double step() const;                        // the grid step, in the convention's arithmetic
  std::uint32_t top(int axis) const;          // Q_k: the largest grid value on the axis
  std::uint32_t quantize(double x, int axis) const;  // clamped to [0, top(axis)]
  double dequantize(std::uint32_t q, int axis) const;
  // The same with step() computed once by the caller (decoding loops: step() is not free).
  double dequantize(std::uint32_t q, int axis, double step) const;
  bool operator==(const Quantization&) const = default;
};

struct CodedGeometry {
  enum class Mode : std::uint8_t { quantized = 1, float32 = 2, float64 = 3 };
  // Which corrector contexts the stream uses (SECTION BYTES above); encoders write the latest.
  static constexpr std::uint8_t kLatestRevision = 3;
  static constexpr std::uint8_t kNearRevision = 2;  // NEAR for free positions (quantized only)
  // The normal axis and WITHIN selection (quantized only, NEAR included).
  static constexpr std::uint8_t kNormalAxisRevision = 3;
  bool normal_axis() const { return mode == Mode::quantized && revision >= kNormalAxisRevision; }
  Mode mode = Mode::quantized;
  std::uint8_t revision = kLatestRevision;  // modes 1 and 2
  Quantization quantization;          // quantized only
  std::vector<std::uint8_t> stream;   // range-coded correctors, or raw doubles (float64)
  bool operator==(const CodedGeometry&) const = default;
};

// Per prediction rule: how many vertices used it. Bits are the range coder's exact costs.
struct GeometryStats {
  std::uint64_t within = 0, across = 0, delta = 0, none = 0, near = 0;
  // SELECTION: vertices whose subset was coded, and those of them not averaging every candidate.
  std::uint64_t selections = 0, subsets = 0;
  double bits = 0;  // 8 * section bytes
  std::uint64_t vertices() const { return within + across + delta + none + near; }
  double within_share() const { return vertices() ? double(within) / double(vertices()) : 0.0; }
};

// Faces in decoded order as compressed rows (face f is vertices[offsets[f] .. offsets[f+1])),
// referencing positions by index. Vertex indices must be below the position count.
struct GeometryFaces {
  std::span<const std::uint32_t> offsets;
  std::span<const std::uint32_t> vertices;
};

// Codes `positions` (decoded order). lossless with non-float input codes raw float64.
CodedGeometry encode_geometry(std::span<const std::array<double, 3>> positions, GeometryFaces faces,
                              const GeometryOptions& options, GeometryStats* stats = nullptr);

// The decoded order that codes the free positions (in no face) cheapest: sorted by the index of
// their nearest referenced position (NEAR above; ties keep their order), the others unmoved.
// `positions` in decoded order, `referenced` per position whether a face uses it; result[j] is
// the index of `positions` to put at j. Empty when there is nothing to sort (no free position,
// lossless, or a grid cannot be fitted: then encode_geometry reports why). encode_geometry
// searches the nearest positions again (the k-d tree is built twice, only for meshes with free
// positions): the price of keeping the order a separate step the connectivity coders share.
std::vector<std::uint32_t> free_position_order(std::span<const std::array<double, 3>> positions,
                                               std::span<const std::uint8_t> referenced, const GeometryOptions& options);

// Decodes `vertex_count` positions. Damaged streams end in ps::Error naming `source` and the
// byte offset (`stream_offset` is where the stream starts in the file), never a crash. The
// faces must be valid (indices below vertex_count); the caller decoded them.
std::vector<std::array<double, 3>> decode_geometry(const CodedGeometry& coded, std::uint32_t vertex_count,
                                                   GeometryFaces faces, const std::string& source = {},
                                                   std::uint64_t stream_offset = 0, GeometryStats* stats = nullptr);

// The section bytes (layout above) and back. read_geometry_section validates the header
// (mode, bits, convention, a finite box with min <= max) and names byte offsets from
// `section_offset`. The header's size, for offsets of the stream: geometry_header_size(mode).
std::vector<std::uint8_t> write_geometry_section(const CodedGeometry& coded);
CodedGeometry read_geometry_section(std::span<const std::uint8_t> bytes, const std::string& source,
                                    std::uint64_t section_offset);
std::size_t geometry_header_size(CodedGeometry::Mode mode);
// Whether a section could hold `vertex_count` positions: raw float64 exactly 24 bytes each;
// coded streams at most 4096 positions per byte (every valid stream spends more than 2e-3 bits
// per position). Containers check it before decoding allocates.
bool geometry_can_hold(const CodedGeometry& coded, std::uint64_t vertex_count);
// The same as a ps::Error at `stream_offset`: "geometry: a stream of N bytes cannot hold V
// positions".
void require_geometry_can_hold(const CodedGeometry& coded, std::uint64_t vertex_count, const std::string& source,
                               std::uint64_t stream_offset);

}  // namespace ps
