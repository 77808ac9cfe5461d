// Geometry coding along the prediction plan (dissertation section 5.1; Isenburg & Alliez
// 2002; the quantized and lossless float modes of geometry.h) and the geometry section bytes.

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <numeric>
#include <optional>
#include <stdexcept>

#include "core/common/error.h"
#include "core/common/input.h"
#include "core/geometry/corrector_coder.h"
#include "core/geometry/free_positions.h"
#include "core/geometry/grid_coder.h"
#include "core/geometry/geometry.h"
#include "core/geometry/normal_axis.h"
#include "core/geometry/prediction.h"

namespace ps {
namespace {

using geometry::CorrectorCoder;
using geometry::GridCoder;
using geometry::GridPoints;
using geometry::GridTop;
using geometry::PlannedVertex;
using geometry::ReferenceCoder;
using geometry::Rule;

// A valid stream spends at least 3 symbols per position in 32-symbol models whose every symbol
// keeps 1/65536 of the range: more than 2e-3 bits, so one byte never holds 4096 positions.
constexpr std::uint64_t kMaxPositionsPerByte = 4096;
static_assert(sizeof(std::array<double, 3>) == 24, "raw float64 positions are copied as packed triples");

bool fits_float(double value) {
  return std::bit_cast<std::uint64_t>(static_cast<double>(static_cast<float>(value))) ==
         std::bit_cast<std::uint64_t>(value);
}

// --- predictions -----------------------------------------------------------------------------

// A prediction and how much its candidates disagreed (CorrectorCoder::spread_of).
template <typename T>
struct Predicted {
  T value;
  std::uint8_t spread = 0;
};

// A NEAR offset's normal axis (revision 3): the plane of the surface around its reference.
geometry::NormalAxis near_axis(const GridCoder& coder, const geometry::CornerIndex& corners, std::uint32_t reference,
                               const GridPoints& q) {
  if (!coder.normal_axis()) return {};
  geometry::PlaneTriangle triangles[geometry::kMaxPlaneFaces];
  const int count = geometry::triangles_around(corners, reference, q, triangles);
  return coder.axes.axis_for(triangles, count, geometry::NormalAxisChooser::kNear);
}

struct QuantizedCounts {
  std::uint64_t near = 0, selections = 0, subsets = 0;
};

// The quantized correctors along the plan; `nearest` (per position its nearest referenced
// one) when some positions are in no face; `normal_axes` for revision 3 (the normal axis and
// WITHIN selection).
std::vector<std::uint8_t> encode_quantized(const std::vector<PlannedVertex>& plan, const GridPoints& q,
                                           const GridTop& top, const geometry::CornerIndex& corners,
                                           const std::vector<std::uint32_t>* nearest, bool normal_axes,
                                           QuantizedCounts& counts) {
  RangeEncoder encoder;
  GridCoder coder(normal_axes ? CodedGeometry::kNormalAxisRevision : CodedGeometry::kNearRevision);
  ReferenceCoder references;
  const auto corrector_from = [&](std::uint32_t v, const std::array<std::uint32_t, 3>& prediction) {
    std::array<std::int64_t, 3> d;
    for (int k = 0; k < 3; ++k) d[k] = geometry::wrapped_corrector(q[v][k], prediction[k], top[k]);
    return d;
  };
  for (const PlannedVertex& p : plan) {
    if (!p.in_no_face || !nearest) {
      coder.encode(encoder, p, q, top);
      continue;
    }
    // A free position: NEAR when it looks cheaper than NONE (the previous position).
    const geometry::GridCandidates g = geometry::grid_candidates(p, q);
    std::array<std::uint32_t, 3> previous{};
    for (int k = 0; k < 3; ++k)
      previous[k] = static_cast<std::uint32_t>(geometry::grid_prediction(g, k, geometry::all_candidates(g), top[k]));
    const std::array<std::int64_t, 3> from_previous = corrector_from(p.vertex, previous);
    const std::uint32_t r = (*nearest)[p.vertex];
    std::array<std::int64_t, 3> from_near{};
    if (r != geometry::kNoVertex) from_near = corrector_from(p.vertex, q[r]);
    const bool near = r != geometry::kNoVertex && int(references.estimate(r)) + geometry::corrector_widths(from_near) <
                                                      1 + geometry::corrector_widths(from_previous);
    references.encode(encoder, near ? r : geometry::kNoVertex);
    const std::array<std::int64_t, 3>& d = near ? from_near : from_previous;
    geometry::NormalAxis axis = near ? near_axis(coder, corners, r, q) : coder.axis_for(p, q);
    coder.correctors.encode(encoder, near ? Rule::near : Rule::none, {}, axis.to_coded(d));
    coder.learn(near ? geometry::NormalAxisChooser::kNear : geometry::NormalAxisChooser::class_of(p), axis, d);
    counts.near += near;
  }
  counts.selections = coder.selections;
  counts.subsets = coder.subsets;
  return encoder.finish();
}

// A double as the nearest float, NaN kept and the range clamped (converting a larger double
// to float is undefined).
float clamp_to_float(double value) {
  if (value > FLT_MAX) return FLT_MAX;
  if (value < -FLT_MAX) return -FLT_MAX;
  return static_cast<float>(value);
}

std::uint32_t ordered(float value);

// Lossless: double arithmetic on the decoded floats (the candidates' mean), rounded to a float;
// the spread counts the floats between the candidates' own predictions.
Predicted<float> predict_float(const PlannedVertex& p, const std::vector<std::array<float, 3>>& x, int k) {
  if (p.count == 0) return {0.f};
  double sum = 0;
  std::uint32_t low = UINT32_MAX, high = 0;
  for (int c = 0; c < p.count; ++c) {
    const geometry::Candidate& candidate = p.candidates[c];
    double value = x[candidate.p1][k];
    if (p.rule != Rule::delta && p.rule != Rule::none) {
      const double p1 = value, p2 = x[candidate.p2][k], p3 = x[candidate.p3][k];
      value = p1 + (double(candidate.coefficient) / 65536.0) * (p1 - p2) - (p2 - p3);
    }
    sum += value;
    const std::uint32_t code = ordered(clamp_to_float(value));
    low = std::min(low, code);
    high = std::max(high, code);
  }
  const double prediction = sum / p.count;
  const std::uint8_t spread = CorrectorCoder::spread_of(high - low, p.count);
  if (std::isnan(prediction)) return {x[p.candidates[0].p1][k], spread};
  return {clamp_to_float(prediction), spread};
}

// Float bits to integers in the floats' order (-NaN < -inf < ... < -0 < +0 < ... < +inf < NaN).
std::uint32_t ordered(float value) {
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(value);
  return bits & 0x80000000u ? ~bits : bits | 0x80000000u;
}
float from_ordered(std::uint32_t code) {
  return std::bit_cast<float>(code & 0x80000000u ? code & 0x7FFFFFFFu : ~code);
}


void count_rule(Rule rule, GeometryStats& stats) {
  switch (rule) {
    case Rule::within: ++stats.within; break;
    case Rule::across: ++stats.across; break;
    case Rule::delta: ++stats.delta; break;
    case Rule::none: ++stats.none; break;
    case Rule::near: ++stats.near; break;
  }
}

void count_rules(const std::vector<PlannedVertex>& plan, GeometryStats& stats) {
  for (const PlannedVertex& p : plan) count_rule(p.rule, stats);
}

// --- free positions (NEAR, revision 2) ----------------------------------------------------------

// Per position: whether some face references it.
std::vector<std::uint8_t> referenced_positions(std::uint32_t n, GeometryFaces faces) {
  std::vector<std::uint8_t> referenced(n, 0);
  for (const std::uint32_t v : faces.vertices) referenced[v] = 1;
  return referenced;
}

std::vector<std::array<std::uint32_t, 3>> grid_values(std::span<const std::array<double, 3>> positions,
                                                      const Quantization& grid) {
  std::vector<std::array<std::uint32_t, 3>> q(positions.size());
  for (std::size_t v = 0; v < positions.size(); ++v)
    for (int k = 0; k < 3; ++k) q[v][k] = grid.quantize(positions[v][k], k);
  return q;
}

}  // namespace

bool geometry_can_hold(const CodedGeometry& coded, std::uint64_t vertex_count) {
  if (coded.mode == CodedGeometry::Mode::float64) return coded.stream.size() == vertex_count * 24;
  return vertex_count <= kMaxPositionsPerByte * coded.stream.size();
}

void require_geometry_can_hold(const CodedGeometry& coded, std::uint64_t vertex_count, const std::string& source,
                               std::uint64_t stream_offset) {
  if (!geometry_can_hold(coded, vertex_count))
    throw Error(source, Location::byte(stream_offset),
                "geometry: a stream of " + std::to_string(coded.stream.size()) + " bytes cannot hold " +
                    std::to_string(vertex_count) + " positions");
}

std::vector<std::uint32_t> free_position_order(std::span<const std::array<double, 3>> positions,
                                               std::span<const std::uint8_t> referenced, const GeometryOptions& options) {
  if (options.lossless) return {};
  const std::uint32_t n = static_cast<std::uint32_t>(positions.size());
  if (std::find(referenced.begin(), referenced.end(), 0) == referenced.end()) return {};
  Quantization grid;
  try {
    grid = Quantization::fit(positions, options.bits, options.convention);
  } catch (const Error&) {
    return {};  // a non-finite coordinate: encode_geometry names it
  }
  const std::vector<std::uint32_t> nearest = geometry::nearest_referenced(grid_values(positions, grid), referenced);
  std::vector<std::uint32_t> free;
  for (std::uint32_t v = 0; v < n; ++v)
    if (!referenced[v]) free.push_back(v);
  std::vector<std::uint32_t> sorted = free;
  std::stable_sort(sorted.begin(), sorted.end(), [&](std::uint32_t a, std::uint32_t b) { return nearest[a] < nearest[b]; });
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  for (std::size_t k = 0; k < free.size(); ++k) order[free[k]] = sorted[k];
  return order;
}

CodedGeometry encode_geometry(std::span<const std::array<double, 3>> positions, GeometryFaces faces,
                              const GeometryOptions& options, GeometryStats* stats) {
  CodedGeometry coded;
  const std::uint32_t n = static_cast<std::uint32_t>(positions.size());
  bool floats = true;
  if (options.lossless)
    for (const auto& p : positions) floats = floats && fits_float(p[0]) && fits_float(p[1]) && fits_float(p[2]);
  if (options.lossless && !floats) {
    coded.mode = CodedGeometry::Mode::float64;
    coded.revision = 0;
    coded.stream.resize(std::size_t(n) * 24);
    if (n) std::memcpy(coded.stream.data(), positions.data(), coded.stream.size());  // 3 doubles each, packed
    if (stats) {
      *stats = {};
      stats->none = n;
      stats->bits = 8.0 * double(coded.stream.size() + geometry_header_size(coded.mode));
    }
    return coded;
  }
  const geometry::CornerIndex corners = geometry::index_corners(n, faces);
  const std::vector<PlannedVertex> plan = geometry::plan_prediction(corners, faces);
  QuantizedCounts counts;
  if (options.lossless) {
    RangeEncoder encoder;
    CorrectorCoder correctors;
    coded.mode = CodedGeometry::Mode::float32;
    coded.revision = 1;  // NEAR is quantized only
    std::vector<std::array<float, 3>> x(n);
    for (std::uint32_t v = 0; v < n; ++v)
      for (int k = 0; k < 3; ++k) x[v][k] = static_cast<float>(positions[v][k]);
    for (const PlannedVertex& p : plan) {
      std::array<std::int64_t, 3> d;
      CorrectorCoder::Spreads spreads;
      for (int k = 0; k < 3; ++k) {
        const Predicted<float> prediction = predict_float(p, x, k);
        d[k] = static_cast<std::int32_t>(ordered(x[p.vertex][k]) - ordered(prediction.value));
        spreads[k] = prediction.spread;
      }
      correctors.encode(encoder, p.rule, spreads, d);
    }
    coded.stream = encoder.finish();
  } else {
    coded.mode = CodedGeometry::Mode::quantized;
    coded.quantization = Quantization::fit(positions, options.bits, options.convention);
    const Quantization& grid = coded.quantization;
    const std::array<std::uint32_t, 3> top = {grid.top(0), grid.top(1), grid.top(2)};
    const std::vector<std::array<std::uint32_t, 3>> q = grid_values(positions, grid);
    const std::vector<std::uint8_t> referenced = referenced_positions(n, faces);
    const bool has_free = std::find(referenced.begin(), referenced.end(), 0) != referenced.end();
    const std::vector<std::uint32_t> nearest = has_free ? geometry::nearest_referenced(q, referenced)
                                                        : std::vector<std::uint32_t>{};
    const std::vector<std::uint32_t>* near = has_free ? &nearest : nullptr;
    coded.stream = encode_quantized(plan, q, top, corners, near, false, counts);
    coded.revision = has_free ? CodedGeometry::kNearRevision : 1;
    if (options.normal_axis) {
      // Revision 3 (the normal axis, WITHIN selection) where smaller: the normal axis loses on
      // a few smooth scans (lato270 +2.5 % at 12 bits) that its running per-class switch does
      // not catch, so the encoder codes both and the revision says which it kept (WITHIN
      // selection alone, tried as a revision of its own, was never the smallest on the shared
      // meshes). Otherwise revision 1 where NEAR cannot occur: the same bytes, readable by
      // older decoders.
      QuantizedCounts with_axes;
      std::vector<std::uint8_t> stream = encode_quantized(plan, q, top, corners, near, true, with_axes);
      if (stream.size() < coded.stream.size()) {
        coded.revision = CodedGeometry::kNormalAxisRevision;
        coded.stream = std::move(stream);
        counts = with_axes;
      }
    }
  }
  if (stats) {
    *stats = {};
    count_rules(plan, *stats);
    stats->none -= counts.near;
    stats->near = counts.near;
    stats->selections = counts.selections;
    stats->subsets = counts.subsets;
    stats->bits = 8.0 * double(coded.stream.size() + geometry_header_size(coded.mode));
  }
  return coded;
}

std::vector<std::array<double, 3>> decode_geometry(const CodedGeometry& coded, std::uint32_t vertex_count,
                                                   GeometryFaces faces, const std::string& source,
                                                   std::uint64_t stream_offset, GeometryStats* stats) {
  const auto fail = [&](std::uint64_t at, const std::string& message) {
    throw Error(source, Location::byte(stream_offset + at), "geometry: " + message);
  };
  std::vector<std::array<double, 3>> positions;
  if (coded.mode == CodedGeometry::Mode::float64) {
    require_geometry_can_hold(coded, vertex_count, source, stream_offset);
    positions.resize(vertex_count);
    for (std::uint32_t v = 0; v < vertex_count; ++v) std::memcpy(positions[v].data(), coded.stream.data() + 24 * v, 24);
    if (stats) {
      *stats = {};
      stats->none = vertex_count;
      stats->bits = 8.0 * double(coded.stream.size() + geometry_header_size(coded.mode));
    }
    return positions;
  }
  require_geometry_can_hold(coded, vertex_count, source, stream_offset);
  for (const std::uint32_t v : faces.vertices)
    if (v >= vertex_count) throw std::logic_error("decode_geometry: a face references a missing vertex");
  std::uint64_t selections = 0, subsets = 0;
  RangeDecoder decoder(coded.stream);
  CorrectorCoder correctors;
  GeometryStats rules;  // per rule counts, for the stats
  positions.resize(vertex_count);
  // Every 1024 positions: stop early on a truncated stream.
  std::size_t planned = 0;
  const auto count = [&](Rule rule) {
    count_rule(rule, rules);
    if ((planned++ & 1023) == 1023) decoder.require_intact(source, stream_offset, "geometry");
  };
  // Each position is decoded as soon as the plan reaches it (the plan never looks at positions).
  if (coded.mode == CodedGeometry::Mode::float32) {
    std::vector<std::array<float, 3>> x(vertex_count);
    geometry::plan_prediction(vertex_count, faces, [&](const PlannedVertex& p) {
      std::array<Predicted<float>, 3> prediction;
      CorrectorCoder::Spreads spreads;
      for (int k = 0; k < 3; ++k) {
        prediction[k] = predict_float(p, x, k);
        spreads[k] = coded.revision == 0 ? 0 : prediction[k].spread;
      }
      const std::array<std::int64_t, 3> d = correctors.decode(decoder, p.rule, spreads);
      for (int k = 0; k < 3; ++k) {
        x[p.vertex][k] = from_ordered(ordered(prediction[k].value) + static_cast<std::uint32_t>(d[k]));
        positions[p.vertex][k] = x[p.vertex][k];
      }
      count(p.rule);
    });
  } else {
    const Quantization& grid = coded.quantization;
    const std::array<std::uint32_t, 3> top = {grid.top(0), grid.top(1), grid.top(2)};
    const double step = grid.step();
    std::vector<std::array<std::uint32_t, 3>> q(vertex_count);
    // Revision 2: which positions are decoded, for NEAR's references.
    const bool near_coding = coded.revision >= CodedGeometry::kNearRevision;
    const geometry::CornerIndex corners = geometry::index_corners(vertex_count, faces);
    GridCoder coder(coded.revision);
    std::vector<std::uint8_t> decoded(near_coding ? vertex_count : 0, 0);
    ReferenceCoder references;
    const auto off_grid = [&](std::int64_t d, int axis) {
      fail(decoder.bytes_read(), "corrector " + std::to_string(d) + " leaves the grid of axis " + std::to_string(axis) +
                                     " (damaged input)");
    };
    geometry::plan_prediction(corners, faces, [&](const PlannedVertex& p) {
      std::optional<std::int64_t> reference;
      if (near_coding && p.in_no_face) {
        reference = references.decode(decoder);
        if (reference && (*reference < 0 || *reference >= std::int64_t(vertex_count) || !decoded[std::size_t(*reference)]))
          fail(decoder.bytes_read(), "the reference " + std::to_string(*reference) + " of free position " +
                                         std::to_string(p.vertex) + " is not a position decoded before it (damaged input)");
      }
      if (near_coding) decoded[p.vertex] = 1;
      if (reference) {
        // NEAR: an offset from the reference in the plane of the surface around it.
        const std::uint32_t r = static_cast<std::uint32_t>(*reference);
        geometry::NormalAxis axis = near_axis(coder, corners, r, q);
        const std::array<std::int64_t, 3> d = axis.from_coded(coder.correctors.decode(decoder, Rule::near, {}));
        coder.learn(geometry::NormalAxisChooser::kNear, axis, d);
        for (int k = 0; k < 3; ++k)
          if (!geometry::apply_corrector(q[r][k], d[k], top[k], q[p.vertex][k])) off_grid(d[k], k);
      } else if (const std::optional<std::array<std::uint32_t, 3>> value = coder.decode(decoder, p, q, top)) {
        q[p.vertex] = *value;
      } else {
        off_grid(coder.bad_corrector, coder.bad_axis);
      }
      for (int k = 0; k < 3; ++k) positions[p.vertex][k] = grid.dequantize(q[p.vertex][k], k, step);
      count(reference ? Rule::near : p.rule);
    });
    selections = coder.selections;
    subsets = coder.subsets;
  }
  decoder.require_intact(source, stream_offset, "geometry");
  if (!decoder.consumed_exactly()) fail(decoder.bytes_read(), "the stream has bytes after its end");
  if (stats) {
    *stats = rules;
    stats->selections = selections;
    stats->subsets = subsets;
    stats->bits = 8.0 * double(coded.stream.size() + geometry_header_size(coded.mode));
  }
  return positions;
}

}  // namespace ps
