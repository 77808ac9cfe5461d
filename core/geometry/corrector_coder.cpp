// Corrector coding with escapes (chapters-5-9 brief section 4.4; format in geometry.h).

#include "core/geometry/corrector_coder.h"

#include <algorithm>
#include <bit>
#include <stdexcept>

namespace ps::geometry {
namespace {

unsigned high_bits(unsigned width) { return width <= 1 ? 0 : std::min(width - 1, 3u); }

std::int32_t width_of(std::int64_t d) {
  return static_cast<std::int32_t>(std::bit_width(static_cast<std::uint64_t>(d < 0 ? -d : d)));
}

}  // namespace

SymbolModel& CorrectorCoder::Models::high_model(unsigned bit_width) {
  std::optional<SymbolModel>& slot = high[bit_width];
  if (!slot) slot.emplace(1u << high_bits(bit_width));
  return *slot;
}

CorrectorCoder::CorrectorCoder() : models_(kRuleCount * 3 * kContexts * kSpreads) {
  for (int rule = 0; rule < 2; ++rule)
    for (int count = 2; count <= kMaxCandidates; ++count) selections_.emplace_back((1u << count) - 1);
}

void CorrectorCoder::encode_selection(RangeEncoder& encoder, Rule rule, int candidates, unsigned mask) {
  selection_model(rule, candidates).encode(encoder, mask - 1);
}

unsigned CorrectorCoder::decode_selection(RangeDecoder& decoder, Rule rule, int candidates) {
  return selection_model(rule, candidates).decode(decoder) + 1;
}

int CorrectorCoder::context(Rule rule, int axis, const std::array<std::int64_t, 3>& d) const {
  if (axis == 0) return 0;
  const Average& average = averages_[static_cast<int>(rule)];
  // 16 * (this vertex's mean width over its earlier axes - their running average).
  const std::int32_t difference = axis == 1 ? 16 * width_of(d[0]) - average.width16[0]
                                            : 8 * (width_of(d[0]) + width_of(d[1])) -
                                                  (average.width16[0] + average.width16[1]) / 2;
  return difference < -24 ? 0 : difference > 24 ? 2 : 1;
}

void CorrectorCoder::learn(Rule rule, const std::array<std::int64_t, 3>& d) {
  Average& average = averages_[static_cast<int>(rule)];
  for (int k = 0; k < 2; ++k) average.width16[k] += (16 * width_of(d[k]) - average.width16[k]) / 8;
}

void CorrectorCoder::encode(RangeEncoder& encoder, Rule rule, const Spreads& spreads,
                            const std::array<std::int64_t, 3>& d) {
  for (int k = 0; k < 3; ++k) encode_one(encoder, models(rule, k, spreads[k] ? 1 : context(rule, k, d), spreads[k]), d[k]);
  learn(rule, d);
}

std::array<std::int64_t, 3> CorrectorCoder::decode(RangeDecoder& decoder, Rule rule, const Spreads& spreads) {
  std::array<std::int64_t, 3> d{};
  for (int k = 0; k < 3; ++k) d[k] = decode_one(decoder, models(rule, k, spreads[k] ? 1 : context(rule, k, d), spreads[k]));
  learn(rule, d);
  return d;
}

void CorrectorCoder::encode_one(RangeEncoder& encoder, Models& m, std::int64_t d) {
  if (d >= -kDirect && d <= kDirect) {
    m.small.encode(encoder, static_cast<std::uint32_t>(d + kDirect));
    return;
  }
  m.small.encode(encoder, 2 * kDirect + 1);
  const std::uint64_t magnitude = static_cast<std::uint64_t>(d < 0 ? -d : d);
  if (magnitude >= (1ull << 32)) throw std::logic_error("geometry: corrector beyond 32 bits");
  const std::uint64_t rest = magnitude - (kDirect + 1);
  const unsigned width = static_cast<unsigned>(std::bit_width(rest));
  m.width.encode(encoder, width);
  if (width >= 2) {
    const unsigned high = high_bits(width), low = width - 1 - high;
    m.high_model(width).encode(encoder, static_cast<std::uint32_t>((rest >> low) & ((1u << high) - 1)));
    if (low) encoder.encode_bits(static_cast<std::uint32_t>(rest & ((1ull << low) - 1)), low);
  }
  m.sign.encode(encoder, d < 0);
}

std::int64_t CorrectorCoder::decode_one(RangeDecoder& decoder, Models& m) {
  const std::uint32_t symbol = m.small.decode(decoder);
  if (symbol <= 2 * kDirect) return std::int64_t(symbol) - kDirect;
  const unsigned width = m.width.decode(decoder);
  std::uint64_t rest = width == 0 ? 0 : 1;
  if (width >= 2) {
    const unsigned high = high_bits(width), low = width - 1 - high;
    rest = (rest << high) | m.high_model(width).decode(decoder);
    rest = (rest << low) | (low ? decoder.decode_bits(low) : 0);
  }
  const std::int64_t magnitude = static_cast<std::int64_t>(rest) + kDirect + 1;
  return m.sign.decode(decoder) ? -magnitude : magnitude;
}

}  // namespace ps::geometry
