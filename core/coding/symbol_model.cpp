// Adaptive multi-symbol model: counts, the periodic rebuild schedule and symbol disabling
// (dissertation sections 2.2 and 4.2.1; schedule documented in symbol_model.h).
#include "core/coding/symbol_model.h"

#include <algorithm>
#include <bit>
#include <cassert>

namespace ps {

SymbolModel::SymbolModel(std::uint32_t symbol_count) : symbol_count_(symbol_count) {
  if (symbol_count < 1 || symbol_count > kMaxSymbols) range_coder::misuse("alphabet size outside 1 .. 4096");
  counts_.resize(symbol_count_);
  cumulative_.resize(symbol_count_);
  enabled_.resize(symbol_count_);
  if (symbol_count_ > kBisectionLimit) {
    // About four table entries per symbol, a power of two, so the bisection after the lookup
    // touches few entries.
    const unsigned table_bits = std::min<unsigned>(kPrecisionBits, std::bit_width(symbol_count_ - 1) + 2);
    table_shift_ = kPrecisionBits - table_bits;
    table_.resize((std::size_t{1} << table_bits) + 1);
  }
  max_cycle_ = std::min((symbol_count_ + 6) * 8, kMaxCycle);
  reset();
}

void SymbolModel::reset() {
  std::fill(counts_.begin(), counts_.end(), 1u);
  std::fill(enabled_.begin(), enabled_.end(), std::uint8_t{1});
  enabled_count_ = symbol_count_;
  total_ = symbol_count_;
  cycle_ = (symbol_count_ + 6) / 2;
  until_update_ = cycle_;
  rebuild();
}

void SymbolModel::disable(std::uint32_t symbol) {
  if (symbol >= symbol_count_) range_coder::misuse("disabling a symbol outside the alphabet");
  if (!enabled_[symbol]) return;
  if (enabled_count_ <= 1) range_coder::misuse("disabling the last enabled symbol");
  enabled_[symbol] = 0;
  --enabled_count_;
  stale_ = true;
}

void SymbolModel::enable(std::uint32_t symbol) {
  if (symbol >= symbol_count_) range_coder::misuse("enabling a symbol outside the alphabet");
  if (enabled_[symbol]) return;
  enabled_[symbol] = 1;
  ++enabled_count_;
  stale_ = true;
}

void SymbolModel::enable_all() {
  if (enabled_count_ == symbol_count_) return;
  std::fill(enabled_.begin(), enabled_.end(), std::uint8_t{1});
  enabled_count_ = symbol_count_;
  stale_ = true;
}

double SymbolModel::probability(std::uint32_t symbol) {
  if (symbol >= symbol_count_) return 0.0;
  if (stale_) rebuild();
  if (!enabled_[symbol]) return 0.0;
  // Relative to the full 2^16 scale, with the rounding remainder (which goes to the last
  // enabled symbol) ignored: the remainder depends on the coder's current length.
  const std::uint32_t end = symbol == last_enabled_ ? (1u << kPrecisionBits) : cumulative_[symbol + 1];
  return static_cast<double>(end - cumulative_[symbol]) / static_cast<double>(1u << kPrecisionBits);
}

void SymbolModel::update() {
  total_ += cycle_ * kIncrement;
  if (total_ > kHalveAbove) {
    total_ = 0;
    for (std::uint32_t& count : counts_) {
      count = (count + 1) >> 1;
      total_ += count;
    }
  }
  rebuild();
  cycle_ = std::min((cycle_ * 5) >> 2, max_cycle_);
  until_update_ = cycle_;
}

void SymbolModel::rebuild() {
  stale_ = false;
  std::uint32_t enabled_total = 0;
  for (std::uint32_t s = 0; s < symbol_count_; ++s)
    if (enabled_[s]) enabled_total += counts_[s];
  // The enabled counts sum to at most 2^15 + kMaxCycle < 2^16, so scale >= 2^15 and every
  // count >= 1 maps to a width >= 1; scale * sum <= 2^31 fits in 32 bits.
  assert(enabled_total > 0 && enabled_total < (1u << kPrecisionBits));
  const std::uint32_t scale = 0x80000000u / enabled_total;
  std::uint32_t sum = 0;
  for (std::uint32_t s = 0; s < symbol_count_; ++s) {
    cumulative_[s] = (scale * sum) >> (31 - kPrecisionBits);
    if (enabled_[s]) {
      sum += counts_[s];
      last_enabled_ = s;
    }
  }
  if (table_.empty()) return;
  // table_[t] = the largest symbol in [0, last_enabled] whose interval starts at or below
  // t << table_shift_: a decoded value in [t, t + 1) << shift has its symbol in
  // [table_[t], table_[t + 1]].
  // Filled a symbol's run at a time (the starts never decrease): the entries below the first
  // threshold at or above symbol s's start belong to s - 1; the rest to the last enabled one.
  std::size_t t = 0;
  for (std::uint32_t s = 1; s <= last_enabled_ && t < table_.size(); ++s) {
    const std::uint32_t first_at_or_above = (cumulative_[s] + (1u << table_shift_) - 1) >> table_shift_;
    const std::size_t end = std::min<std::size_t>(table_.size(), first_at_or_above);
    for (; t < end; ++t) table_[t] = static_cast<std::uint16_t>(s - 1);
  }
  for (; t < table_.size(); ++t) table_[t] = static_cast<std::uint16_t>(last_enabled_);
}

std::uint32_t SymbolModel::find_with_table(std::uint32_t scaled_value) const {
  // scaled_value = value / step can pass 2^16 inside the last enabled symbol's remainder.
  const std::uint32_t t = scaled_value >> table_shift_;
  if (t + 1 >= table_.size()) return last_enabled_;
  std::uint32_t first = table_[t];
  std::uint32_t past = table_[t + 1] + 1u;
  while (past - first > 1) {
    const std::uint32_t middle = (first + past) >> 1;
    if (cumulative_[middle] <= scaled_value)
      first = middle;
    else
      past = middle;
  }
  return first;
}

}  // namespace ps
