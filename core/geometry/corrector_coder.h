#pragma once
// Corrector coding (internal header; the format is documented in geometry.h, after the SGP
// 2005 coder's integer compressor, chapters-5-9 brief section 4.4): a small-magnitude
// alphabet with an escape; escaped magnitudes as bit width, three high bits and raw low bits.
// A vertex's y and z correctors are coded in one of three contexts chosen by how large its
// earlier axes' correctors were against their running average (a poor prediction is usually
// poor on every axis).

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/coding/coding.h"
#include "core/geometry/prediction.h"

namespace ps::geometry {

class CorrectorCoder {
 public:
  static constexpr std::int64_t kDirect = 15;  // |d| <= 15 is one symbol
  CorrectorCoder();

  // How much a vertex's averaged predictions disagreed, per axis: 0 for one prediction (or
  // DELTA, NONE), else 1 + the bit width of max - min of the candidates' predictions, at most
  // kSpreads - 1. Disagreeing parallelograms predict a vertex poorly.
  static constexpr int kSpreads = 6;
  using Spreads = std::array<std::uint8_t, 3>;
  // Inline: asked for every axis of every position.
  static std::uint8_t spread_of(std::uint64_t candidate_range, int candidates) {
    if (candidates < 2) return 0;
    return static_cast<std::uint8_t>(std::min<unsigned>(1 + std::bit_width(candidate_range), kSpreads - 1));
  }

  // Whether the encoder chooses which of a vertex's predictions to average (quantized mode):
  // ACROSS with two or more parallelograms that disagree by at least 8 grid steps on an axis
  // (a crease or an irregular triangulation between them).
  static bool selectable(Rule rule, int candidates, const Spreads& spreads) {
    return rule == Rule::across && candidates >= 2 &&
           std::max({spreads[0], spreads[1], spreads[2]}) == kSpreads - 1;
  }
  // Revision 3: also WITHIN with two or more polygonal parallelograms that differ by at
  // least 4 grid steps on some axis (`range`: the largest max - min over the axes).
  static constexpr std::uint64_t kWithinSelectionGate = 4;
  static bool selectable_within(Rule rule, int candidates, std::uint64_t range) {
    return rule == Rule::within && candidates >= 2 && range >= kWithinSelectionGate;
  }
  // The chosen subset as a mask (bit c: candidate c; not 0), one symbol per candidate count.
  // WITHIN's selections (revision 3) have their own models.
  void encode_selection(RangeEncoder& encoder, Rule rule, int candidates, unsigned mask);
  unsigned decode_selection(RangeDecoder& decoder, Rule rule, int candidates);

  // One vertex's correctors, x y z; |d| < 2^32.
  void encode(RangeEncoder& encoder, Rule rule, const Spreads& spreads, const std::array<std::int64_t, 3>& d);
  // Any bytes give correctors with |d| < 2^32 + 16; the caller checks their range.
  std::array<std::int64_t, 3> decode(RangeDecoder& decoder, Rule rule, const Spreads& spreads);

 private:
  static constexpr unsigned kWidths = 33;    // bit widths 0 .. 32 of |d| - 16
  static constexpr unsigned kHighBits = 3;   // bits below the leading one, modelled
  struct Models {
    SymbolModel small{2 * kDirect + 2};  // d + 15, then the escape
    SymbolModel width{kWidths};
    std::array<std::optional<SymbolModel>, kWidths> high;  // per width, made on first use
    BitModel sign;
    SymbolModel& high_model(unsigned bit_width);
  };
  static constexpr int kContexts = 3;
  // Per rule: the running average bit width of the x and y correctors, in 1/16 bits.
  struct Average {
    std::int32_t width16[2] = {0, 0};
  };
  int context(Rule rule, int axis, const std::array<std::int64_t, 3>& d) const;
  void learn(Rule rule, const std::array<std::int64_t, 3>& d);
  // Made on first use: a fresh model is the same whenever it is made, and most of the 216
  // are never used by a small mesh (making them all, about 30000 allocations, dominated its
  // decoding time).
  Models& models(Rule rule, int axis, int context, std::uint8_t spread) {
    const int index = ((static_cast<int>(rule) * 3 + axis) * kContexts + context) * kSpreads + spread;
    std::unique_ptr<Models>& slot = models_[index];
    if (!slot) [[unlikely]] slot = std::make_unique<Models>();
    return *slot;
  }
  void encode_one(RangeEncoder& encoder, Models& m, std::int64_t d);
  std::int64_t decode_one(RangeDecoder& decoder, Models& m);
  std::vector<std::unique_ptr<Models>> models_;
  std::vector<SymbolModel> selections_;  // per candidate count 2 .. kMaxCandidates: ACROSS, then WITHIN
  SymbolModel& selection_model(Rule rule, int candidates) {
    return selections_[(rule == Rule::within ? kMaxCandidates - 1 : 0) + candidates - 2];
  }
  Average averages_[kRuleCount];
};

}  // namespace ps::geometry
