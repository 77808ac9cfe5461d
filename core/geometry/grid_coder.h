#pragma once
// Quantized positions along a prediction plan (internal header; the rules and the format are
// in geometry.h): each planned position's candidates on the grid, the encoder's choice among
// them, the normal axis and the correctors, with the models of one stream of positions.
// core/geometry codes a mesh's positions in one pass; the streaming coder (core/streamcode,
// format version 6) codes each block's new positions with the same models carried from block
// to block.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/coding/coding.h"
#include "core/geometry/corrector_coder.h"
#include "core/geometry/normal_axis.h"
#include "core/geometry/prediction.h"

namespace ps::geometry {

using GridPoints = std::vector<std::array<std::uint32_t, 3>>;
using GridTop = std::array<std::uint32_t, 3>;  // per axis the largest grid value

// Each candidate's own prediction per axis (integers), and how much they disagree.
struct GridCandidates {
  std::array<std::array<std::int64_t, kMaxCandidates>, 3> value{};
  int count = 0;
  CorrectorCoder::Spreads spreads{};
  std::uint64_t range = 0;  // the largest max - min of the candidates over the axes
};
GridCandidates grid_candidates(const PlannedVertex& p, const GridPoints& q);
inline unsigned all_candidates(const GridCandidates& g) { return (1u << g.count) - 1; }
// The mean of the candidates in `mask` (bit c: candidate c) rounded, clamped into [0, top].
std::int64_t grid_prediction(const GridCandidates& g, int k, unsigned mask, std::uint32_t top);
// The corrector of `actual` against `prediction`, wrapped into the axis' range.
std::int64_t wrapped_corrector(std::int64_t actual, std::int64_t prediction, std::uint32_t top);
// prediction + d wrapped into [0, top] as the encoder wrapped it; false when still outside
// (damaged input).
bool apply_corrector(std::int64_t prediction, std::int64_t d, std::uint32_t top, std::uint32_t& out);
// The sum of the correctors' bit widths: the encoder's estimate of their cost.
int corrector_widths(const std::array<std::int64_t, 3>& d);
// The spreads in the order the normal axis codes the axes.
CorrectorCoder::Spreads permuted(const CorrectorCoder::Spreads& spreads, const NormalAxis& axis);

// The models of one stream of quantized positions and the per-position coding of planned
// (not NEAR) positions. `revision` is the geometry revision's behaviour: 0 no spread contexts
// and no selection, 1 and 2 ACROSS selection, 3 also WITHIN selection and the normal axis.
class GridCoder {
 public:
  explicit GridCoder(unsigned revision) : revision_(revision) {}
  bool normal_axis() const { return revision_ >= 3; }
  // The candidates of a planned position as this revision codes them.
  GridCandidates candidates(const PlannedVertex& p, const GridPoints& q) const;
  // Whether the encoder chooses which candidates to average (a coded selection).
  bool selects(const GridCandidates& g, Rule rule) const;

  // A planned position whose grid value is q[p.vertex]: its selection, then its correctors.
  void encode(RangeEncoder& encoder, const PlannedVertex& p, const GridPoints& q, const GridTop& top);
  // The grid value of a planned position, or nullopt when a corrector leaves the grid (damaged
  // input: `bad_corrector` and `bad_axis` say which).
  std::optional<std::array<std::uint32_t, 3>> decode(RangeDecoder& decoder, const PlannedVertex& p,
                                                     const GridPoints& q, const GridTop& top);
  std::int64_t bad_corrector = 0;
  int bad_axis = 0;

  // The parts a caller with rules of its own (core/geometry's NEAR) codes with.
  CorrectorCoder correctors;
  NormalAxisChooser axes;
  // The normal axis of a planned position (x y z before revision 3).
  NormalAxis axis_for(const PlannedVertex& p, const GridPoints& q) const {
    return normal_axis() ? axes.axis_for(p, q) : NormalAxis{};
  }
  void learn(NormalAxisChooser::Class c, const NormalAxis& axis, const std::array<std::int64_t, 3>& d) {
    if (normal_axis()) axes.learn(c, axis, d);
  }

  // Counted as coded: positions with a coded selection, and those that chose a proper subset.
  std::uint64_t selections = 0, subsets = 0;

 private:
  unsigned revision_;
};

}  // namespace ps::geometry
