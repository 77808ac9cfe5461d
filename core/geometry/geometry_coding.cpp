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
#include "core/geometry/geometry.h"
#include "core/geometry/normal_axis.h"
#include "core/geometry/prediction.h"

namespace ps {
namespace {

using geometry::CorrectorCoder;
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

// The floor of a / b for b > 0 (integer division truncates towards zero).
std::int64_t floor_divide(std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// A prediction and how much its candidates disagreed (CorrectorCoder::spread_of).
template <typename T>
struct Predicted {
  T value;
  std::uint8_t spread = 0;
};

// Quantized: each candidate's own prediction per axis, integers.
struct GridCandidates {
  std::array<std::array<std::int64_t, geometry::kMaxCandidates>, 3> value{};
  int count = 0;
  CorrectorCoder::Spreads spreads{};
  std::uint64_t range = 0;  // the largest max - min of the candidates over the axes
};

// Whether the encoder chooses the candidates (revision 3: WITHIN too).
bool selectable(const GridCandidates& g, Rule rule, bool revision3) {
  return CorrectorCoder::selectable(rule, g.count, g.spreads) ||
         (revision3 && CorrectorCoder::selectable_within(rule, g.count, g.range));
}

GridCandidates grid_candidates(const PlannedVertex& p, const std::vector<std::array<std::uint32_t, 3>>& q) {
  GridCandidates g;
  g.count = p.count;
  if (p.count == 0) return g;
  const bool parallelogram = p.rule != Rule::delta && p.rule != Rule::none;
  // Candidate by candidate, so each one's three positions are read once for all axes.
  for (int c = 0; c < p.count; ++c) {
    const geometry::Candidate& candidate = p.candidates[c];
    const std::array<std::uint32_t, 3>& first = q[candidate.p1];
    for (int k = 0; k < 3; ++k) g.value[k][c] = first[k];
    if (!parallelogram) continue;
    const std::array<std::uint32_t, 3>& second = q[candidate.p2];
    const std::array<std::uint32_t, 3>& third = q[candidate.p3];
    if (candidate.coefficient == 0) {  // ACROSS and quads: the plain parallelogram (the same value)
      for (int k = 0; k < 3; ++k) g.value[k][c] = std::int64_t(first[k]) - second[k] + third[k];
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      const std::int64_t p1 = first[k], p2 = second[k], p3 = third[k];
      g.value[k][c] = p1 + ((std::int64_t(candidate.coefficient) * (p1 - p2) + 32768) >> 16) - p2 + p3;
    }
  }
  const int spread_candidates = p.rule == Rule::across ? p.count : 1;
  for (int k = 0; k < 3; ++k) {
    const auto [low, high] = std::minmax_element(g.value[k].begin(), g.value[k].begin() + p.count);
    const std::uint64_t range = static_cast<std::uint64_t>(*high - *low);
    g.spreads[k] = CorrectorCoder::spread_of(range, spread_candidates);
    g.range = std::max(g.range, range);
  }
  return g;
}

// The mean of the candidates in `mask` (bit c: candidate c) rounded, clamped into [0, top].
std::int64_t grid_prediction(const GridCandidates& g, int k, unsigned mask, std::uint32_t top) {
  std::int64_t sum = 0, used = 0;
  for (int c = 0; c < g.count; ++c)
    if (mask >> c & 1u) {
      sum += g.value[k][c];
      ++used;
    }
  if (used == 0) return 0;
  const std::int64_t prediction = floor_divide(2 * sum + used, 2 * used);
  return prediction < 0 ? 0 : prediction > top ? top : prediction;
}

// The spreads in the order the normal axis codes the axes.
CorrectorCoder::Spreads permuted(const CorrectorCoder::Spreads& spreads, const geometry::NormalAxis& axis) {
  return {spreads[axis.order[0]], spreads[axis.order[1]], spreads[axis.order[2]]};
}

unsigned all_candidates(const GridCandidates& g) { return (1u << g.count) - 1; }

// The corrector of `actual` against `prediction`, wrapped into the axis' range.
std::int64_t wrapped_corrector(std::int64_t actual, std::int64_t prediction, std::uint32_t top) {
  const std::int64_t range = std::int64_t(top) + 1, low = -(range / 2);
  std::int64_t d = actual - prediction;
  if (d < low) d += range;
  else if (d > low + range - 1) d -= range;
  return d;
}

// The sum of the correctors' bit widths: the encoder's estimate of their cost.
int corrector_widths(const std::array<std::int64_t, 3>& d) {
  int widths = 0;
  for (const std::int64_t x : d) widths += static_cast<int>(std::bit_width(static_cast<std::uint64_t>(x < 0 ? -x : x)));
  return widths;
}

// The encoder's choice of candidates when it may choose (CorrectorCoder::selectable): the
// subset whose correctors are shortest (sum of bit widths; ties: the most candidates first,
// then the lowest mask).
unsigned choose_candidates(const GridCandidates& g, const std::array<std::uint32_t, 3>& actual,
                           const std::array<std::uint32_t, 3>& top) {
  unsigned best = all_candidates(g);
  int best_cost = INT32_MAX;
  for (unsigned mask = all_candidates(g); mask > 0; --mask) {
    std::array<std::int64_t, 3> d;
    for (int k = 0; k < 3; ++k) d[k] = wrapped_corrector(actual[k], grid_prediction(g, k, mask, top[k]), top[k]);
    const int cost = corrector_widths(d);
    if (cost < best_cost) {
      best_cost = cost;
      best = mask;
    }
  }
  return best;
}

// Revision 3's normal axes along one stream: encoder and decoder make the same calls, the
// position's rule as coded (NEAR for a free position coded next to `reference`). Off, every
// position keeps x y z.
class NormalAxes {
 public:
  NormalAxes(bool on, const geometry::CornerIndex& corners) : on_(on), corners_(corners) {}
  bool on() const { return on_; }
  geometry::NormalAxis axis(const PlannedVertex& p, Rule rule, std::uint32_t reference,
                            const std::vector<std::array<std::uint32_t, 3>>& q) const {
    if (!on_) return {};
    if (rule != Rule::near) return chooser_.axis_for(p, q);
    // A NEAR offset's plane is the surface around its reference.
    geometry::PlaneTriangle triangles[geometry::kMaxPlaneFaces];
    const int count = geometry::triangles_around(corners_, reference, q, triangles);
    return chooser_.axis_for(triangles, count, geometry::NormalAxisChooser::kNear);
  }
  // After the position's correctors d (x y z) were coded through `axis`.
  void learn(const PlannedVertex& p, Rule rule, const geometry::NormalAxis& axis, const std::array<std::int64_t, 3>& d) {
    if (!on_) return;
    chooser_.learn(rule == Rule::near ? geometry::NormalAxisChooser::kNear : geometry::NormalAxisChooser::class_of(p),
                   axis, d);
  }

 private:
  bool on_;
  const geometry::CornerIndex& corners_;
  geometry::NormalAxisChooser chooser_;
};

struct QuantizedCounts {
  std::uint64_t near = 0, selections = 0, subsets = 0;
};

// The quantized correctors along the plan; `nearest` (per position its nearest referenced
// one) when some positions are in no face; `normal_axes` for revision 3 (the normal axis and
// WITHIN selection).
std::vector<std::uint8_t> encode_quantized(const std::vector<PlannedVertex>& plan,
                                           const std::vector<std::array<std::uint32_t, 3>>& q,
                                           const std::array<std::uint32_t, 3>& top,
                                           const geometry::CornerIndex& corners,
                                           const std::vector<std::uint32_t>* nearest, bool normal_axes,
                                           QuantizedCounts& counts) {
  RangeEncoder encoder;
  CorrectorCoder correctors;
  ReferenceCoder references;
  NormalAxes axes(normal_axes, corners);
  const auto corrector_from = [&](std::uint32_t v, const std::array<std::uint32_t, 3>& prediction) {
    std::array<std::int64_t, 3> d;
    for (int k = 0; k < 3; ++k) d[k] = wrapped_corrector(q[v][k], prediction[k], top[k]);
    return d;
  };
  for (const PlannedVertex& p : plan) {
    const GridCandidates g = grid_candidates(p, q);
    if (p.in_no_face && nearest) {
      // NEAR when it looks cheaper than NONE (the previous position).
      std::array<std::uint32_t, 3> previous{};
      for (int k = 0; k < 3; ++k) previous[k] = static_cast<std::uint32_t>(grid_prediction(g, k, all_candidates(g), top[k]));
      const std::array<std::int64_t, 3> from_previous = corrector_from(p.vertex, previous);
      const std::uint32_t r = (*nearest)[p.vertex];
      std::array<std::int64_t, 3> from_near{};
      if (r != geometry::kNoVertex) from_near = corrector_from(p.vertex, q[r]);
      const bool near = r != geometry::kNoVertex &&
                        int(references.estimate(r)) + corrector_widths(from_near) < 1 + corrector_widths(from_previous);
      references.encode(encoder, near ? r : geometry::kNoVertex);
      const Rule rule = near ? Rule::near : Rule::none;
      const std::array<std::int64_t, 3>& d = near ? from_near : from_previous;
      geometry::NormalAxis axis = axes.axis(p, rule, r, q);
      correctors.encode(encoder, rule, {}, axis.to_coded(d));
      axes.learn(p, rule, axis, d);
      counts.near += near;
      continue;
    }
    unsigned mask = all_candidates(g);
    if (selectable(g, p.rule, normal_axes)) {
      mask = choose_candidates(g, q[p.vertex], top);
      correctors.encode_selection(encoder, p.rule, g.count, mask);
      ++counts.selections;
      counts.subsets += mask != all_candidates(g);
    }
    std::array<std::int64_t, 3> d;
    for (int k = 0; k < 3; ++k) d[k] = wrapped_corrector(q[p.vertex][k], grid_prediction(g, k, mask, top[k]), top[k]);
    geometry::NormalAxis axis = axes.axis(p, p.rule, geometry::kNoVertex, q);
    correctors.encode(encoder, p.rule, permuted(g.spreads, axis), axis.to_coded(d));
    axes.learn(p, p.rule, axis, d);
  }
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
    NormalAxes axes(coded.normal_axis(), corners);
    std::vector<std::uint8_t> decoded(near_coding ? vertex_count : 0, 0);
    ReferenceCoder references;
    geometry::plan_prediction(corners, faces, [&](const PlannedVertex& p) {
      GridCandidates g = grid_candidates(p, q);
      if (coded.revision == 0) g.spreads = {};
      Rule rule = p.rule;
      std::uint32_t reference = geometry::kNoVertex;
      if (near_coding) {
        if (p.in_no_face) {
          if (const std::optional<std::int64_t> r = references.decode(decoder)) {
            if (*r < 0 || *r >= std::int64_t(vertex_count) || !decoded[std::size_t(*r)])
              fail(decoder.bytes_read(), "the reference " + std::to_string(*r) + " of free position " +
                                             std::to_string(p.vertex) + " is not a position decoded before it (damaged input)");
            rule = Rule::near;
            reference = static_cast<std::uint32_t>(*r);
            for (int k = 0; k < 3; ++k) g.value[k][0] = q[reference][k];
            g.count = 1;
          }
        }
        decoded[p.vertex] = 1;
      }
      unsigned mask = all_candidates(g);
      if (coded.revision > 0 && selectable(g, p.rule, axes.on())) {
        mask = correctors.decode_selection(decoder, p.rule, g.count);
        ++selections;
        subsets += mask != all_candidates(g);
      }
      geometry::NormalAxis axis = axes.axis(p, rule, reference, q);
      const std::array<std::int64_t, 3> d = axis.from_coded(correctors.decode(decoder, rule, permuted(g.spreads, axis)));
      axes.learn(p, rule, axis, d);
      for (int k = 0; k < 3; ++k) {
        const std::int64_t range = std::int64_t(top[k]) + 1;
        std::int64_t value = grid_prediction(g, k, mask, top[k]) + d[k];
        if (value < 0) value += range;
        else if (value >= range) value -= range;
        if (value < 0 || value >= range)
          fail(decoder.bytes_read(), "corrector " + std::to_string(d[k]) + " leaves the grid of axis " +
                                         std::to_string(k) + " (damaged input)");
        q[p.vertex][k] = static_cast<std::uint32_t>(value);
        positions[p.vertex][k] = grid.dequantize(q[p.vertex][k], k, step);
      }
      count(rule);
    });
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
