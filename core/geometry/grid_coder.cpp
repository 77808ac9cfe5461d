// Quantized positions along a prediction plan (grid_coder.h; the rules are in geometry.h).

#include "core/geometry/grid_coder.h"

#include <algorithm>
#include <bit>
#include <climits>

namespace ps::geometry {
namespace {

// The floor of a / b for b > 0 (integer division truncates towards zero).
std::int64_t floor_divide(std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// The encoder's choice of candidates when it may choose: the subset whose correctors are
// shortest (sum of bit widths; ties: the most candidates first, then the lowest mask).
unsigned choose_candidates(const GridCandidates& g, const std::array<std::uint32_t, 3>& actual, const GridTop& top) {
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

}  // namespace

GridCandidates grid_candidates(const PlannedVertex& p, const GridPoints& q) {
  GridCandidates g;
  g.count = p.count;
  if (p.count == 0) return g;
  const bool parallelogram = p.rule != Rule::delta && p.rule != Rule::none;
  // Candidate by candidate, so each one's three positions are read once for all axes.
  for (int c = 0; c < p.count; ++c) {
    const Candidate& candidate = p.candidates[c];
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

std::int64_t wrapped_corrector(std::int64_t actual, std::int64_t prediction, std::uint32_t top) {
  const std::int64_t range = std::int64_t(top) + 1, low = -(range / 2);
  std::int64_t d = actual - prediction;
  if (d < low) d += range;
  else if (d > low + range - 1) d -= range;
  return d;
}

bool apply_corrector(std::int64_t prediction, std::int64_t d, std::uint32_t top, std::uint32_t& out) {
  const std::int64_t range = std::int64_t(top) + 1;
  std::int64_t value = prediction + d;
  if (value < 0) value += range;
  else if (value >= range) value -= range;
  if (value < 0 || value >= range) return false;
  out = static_cast<std::uint32_t>(value);
  return true;
}

int corrector_widths(const std::array<std::int64_t, 3>& d) {
  int widths = 0;
  for (const std::int64_t x : d) widths += static_cast<int>(std::bit_width(static_cast<std::uint64_t>(x < 0 ? -x : x)));
  return widths;
}

CorrectorCoder::Spreads permuted(const CorrectorCoder::Spreads& spreads, const NormalAxis& axis) {
  return {spreads[axis.order[0]], spreads[axis.order[1]], spreads[axis.order[2]]};
}

GridCandidates GridCoder::candidates(const PlannedVertex& p, const GridPoints& q) const {
  GridCandidates g = grid_candidates(p, q);
  if (revision_ == 0) g.spreads = {};
  return g;
}

bool GridCoder::selects(const GridCandidates& g, Rule rule) const {
  return revision_ > 0 && (CorrectorCoder::selectable(rule, g.count, g.spreads) ||
                           (revision_ >= 3 && CorrectorCoder::selectable_within(rule, g.count, g.range)));
}

void GridCoder::encode(RangeEncoder& encoder, const PlannedVertex& p, const GridPoints& q, const GridTop& top) {
  const GridCandidates g = candidates(p, q);
  const std::array<std::uint32_t, 3>& actual = q[p.vertex];
  unsigned mask = all_candidates(g);
  if (selects(g, p.rule)) {
    mask = choose_candidates(g, actual, top);
    correctors.encode_selection(encoder, p.rule, g.count, mask);
    ++selections;
    subsets += mask != all_candidates(g);
  }
  std::array<std::int64_t, 3> d;
  for (int k = 0; k < 3; ++k) d[k] = wrapped_corrector(actual[k], grid_prediction(g, k, mask, top[k]), top[k]);
  NormalAxis axis = axis_for(p, q);
  correctors.encode(encoder, p.rule, permuted(g.spreads, axis), axis.to_coded(d));
  learn(NormalAxisChooser::class_of(p), axis, d);
}

std::optional<std::array<std::uint32_t, 3>> GridCoder::decode(RangeDecoder& decoder, const PlannedVertex& p,
                                                              const GridPoints& q, const GridTop& top) {
  const GridCandidates g = candidates(p, q);
  unsigned mask = all_candidates(g);
  if (selects(g, p.rule)) {
    mask = correctors.decode_selection(decoder, p.rule, g.count);
    ++selections;
    subsets += mask != all_candidates(g);
  }
  NormalAxis axis = axis_for(p, q);
  const std::array<std::int64_t, 3> d = axis.from_coded(correctors.decode(decoder, p.rule, permuted(g.spreads, axis)));
  learn(NormalAxisChooser::class_of(p), axis, d);
  std::array<std::uint32_t, 3> out;
  for (int k = 0; k < 3; ++k) {
    if (!apply_corrector(grid_prediction(g, k, mask, top[k]), d[k], top[k], out[k])) {
      bad_corrector = d[k];
      bad_axis = k;
      return std::nullopt;
    }
  }
  return out;
}

}  // namespace ps::geometry
