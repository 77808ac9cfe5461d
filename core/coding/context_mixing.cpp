// Context mixing for symbol sequences (see context_mixing.h).

#include "core/coding/context_mixing.h"

#include <algorithm>
#include <bit>

namespace ps {
namespace {

// Parameters of the format (measured on Face Fixer's labels of the shared meshes, see
// core/connectivity/README.md).
constexpr std::uint32_t kCountLimit = 60;
constexpr std::int32_t kLearningRate = 20;        // weight step: stretch * error * 20 / 2^14
constexpr std::int32_t kInitialWeight = 19661;    // 0.3 in 16 fractional bits
constexpr std::int32_t kBias = 256;               // the bias input: logit 1
constexpr std::int32_t kMaxWeight = 1 << 22;      // 64
constexpr std::uint32_t kMinTableBits = 10, kMaxTableBits = 18;

// squash(d) = 4096 / (1 + e^(-d / 256)) at d = -2048, -1920, ..., 2048, interpolated between.
constexpr std::array<std::int32_t, 33> kSquashKnots = {1,    2,    4,    6,    10,   17,   27,   45,   74,
                                                       120,  194,  311,  488,  747,  1102, 1546, 2048, 2550,
                                                       2994, 3349, 3608, 3785, 3902, 3976, 4022, 4051, 4069,
                                                       4079, 4086, 4090, 4092, 4094, 4095};

// Logit (8 fractional bits, clamped to +-2047) to a 12-bit probability.
std::int32_t squash(std::int32_t d) {
  if (d > 2047) return 4095;
  if (d < -2047) return 1;
  const std::int32_t w = d & 127, i = (d >> 7) + 16;
  return (kSquashKnots[i] * (128 - w) + kSquashKnots[i + 1] * w + 64) >> 7;
}

// The inverse of squash on 12-bit probabilities.
struct StretchTable {
  std::array<std::int16_t, 4096> value{};
  StretchTable() {
    std::int32_t next = 0;
    for (std::int32_t d = -2047; d <= 2047; ++d) {
      const std::int32_t p = squash(d);
      for (; next <= p; ++next) value[next] = static_cast<std::int16_t>(d);
    }
    for (; next < 4096; ++next) value[next] = 2047;
  }
};
const StretchTable kStretch;

// Adaptation rate after the n-th bit: 2^16 / (n + 1.5).
struct RateTable {
  std::array<std::int32_t, kCountLimit + 1> value{};
  RateTable() {
    for (std::uint32_t n = 0; n <= kCountLimit; ++n) value[n] = static_cast<std::int32_t>((131072 + (2 * n + 3) / 2) / (2 * n + 3));
  }
};
const RateTable kRate;

std::uint32_t ceil_log2(std::uint64_t n) { return n <= 1 ? 0 : static_cast<std::uint32_t>(std::bit_width(n - 1)); }

}  // namespace

ContextMixingModel::ContextMixingModel(std::uint32_t symbol_count, std::uint32_t decisions,
                                       std::uint64_t expected_symbols)
    : symbol_count_(symbol_count), decisions_(decisions) {
  if (symbol_count < 2 || symbol_count > kMaxSymbols || decisions < 1 || decisions > kMaxDecisions)
    range_coder::misuse("context mixing: symbol or decision count out of range");
  table_bits_ = std::clamp(ceil_log2(expected_symbols) + 1, kMinTableBits, kMaxTableBits);
  const std::uint32_t symbol_bits = ceil_log2(symbol_count);
  for (std::size_t i = 0; i < kOrders.size(); ++i) {
    Order& order = orders_[i];
    // Exact when symbol_count^k contexts fit (symbol_bits * k bits bound it from above).
    order.exact = symbol_bits * kOrders[i] <= table_bits_;
    std::uint64_t contexts = 1;
    if (order.exact)
      for (std::uint32_t k = 0; k < kOrders[i]; ++k) contexts *= symbol_count;
    else
      contexts = std::uint64_t(1) << table_bits_;
    order.counters.assign(static_cast<std::size_t>(contexts) * decisions, Counter{});
  }
  std::array<std::int32_t, kInputs> initial;
  initial.fill(kInitialWeight);
  weights_.assign(decisions, initial);
  select_contexts();
}

void ContextMixingModel::select_contexts() {
  for (std::size_t i = 0; i < kOrders.size(); ++i) {
    const std::uint32_t k = kOrders[i];
    std::uint64_t index = 0;
    if (orders_[i].exact) {
      for (std::uint32_t j = k; j-- > 0;) index = index * symbol_count_ + (recent_ >> (4 * j) & 15);
    } else {
      // The last k symbols' nibbles (the newest 16 in recent_, the older ones in older_),
      // hashed with the order; the top bits index the table.
      const std::uint64_t newer = k >= 16 ? recent_ : recent_ & ((std::uint64_t(1) << (4 * k)) - 1);
      const std::uint64_t older = k <= 16 ? 0 : older_ & ((std::uint64_t(1) << (4 * (k - 16))) - 1);
      std::uint64_t h = (newer + k) * 0x9E3779B97F4A7C15ull ^ older * 0xC2B2AE3D27D4EB4Full;
      h = (h ^ (h >> 29)) * 0xBF58476D1CE4E5B9ull;
      index = h >> (64 - table_bits_);
    }
    context_[i] = static_cast<std::uint32_t>(index * decisions_);
  }
}

void ContextMixingModel::push(std::uint32_t symbol) {
  older_ = older_ << 4 | recent_ >> 60;
  recent_ = recent_ << 4 | symbol;
  select_contexts();
}

std::uint32_t ContextMixingModel::predict(std::uint32_t decision) {
  const std::array<std::int32_t, kInputs>& w = weights_[decision];
  std::int64_t dot = 0;
  for (std::size_t i = 0; i < kOrders.size(); ++i) {
    stretched_[i] = kStretch.value[orders_[i].counters[context_[i] + decision].p >> 4];
    dot += std::int64_t(w[i]) * stretched_[i];
  }
  stretched_[kOrders.size()] = kBias;
  dot += std::int64_t(w[kOrders.size()]) * kBias;
  const std::int64_t logit = std::clamp<std::int64_t>(dot >> 16, -2047, 2047);
  p_ = static_cast<std::uint32_t>(std::clamp<std::int32_t>(squash(static_cast<std::int32_t>(logit)), 1, 4095));
  return p_;
}

void ContextMixingModel::learn(std::uint32_t decision, bool bit) {
  const std::int32_t error = ((bit ? 4096 : 0) - static_cast<std::int32_t>(p_)) * kLearningRate;
  std::array<std::int32_t, kInputs>& w = weights_[decision];
  // Clamped so that the dot product stays far inside 64 bits whatever the input.
  for (std::size_t i = 0; i < kInputs; ++i) w[i] = std::clamp(w[i] + ((stretched_[i] * error) >> 14), -kMaxWeight, kMaxWeight);
  const std::int32_t target = bit ? 65535 : 0;
  for (std::size_t i = 0; i < kOrders.size(); ++i) {
    Counter& c = orders_[i].counters[context_[i] + decision];
    if (c.n < kCountLimit) ++c.n;
    c.p = static_cast<std::uint16_t>(c.p + (((target - std::int32_t(c.p)) * kRate.value[c.n]) >> 16));
  }
}

void ContextMixingModel::encode(RangeEncoder& encoder, std::uint32_t decision, bool bit) {
  const std::uint32_t p = predict(decision);
  encoder.encode_binary((4096 - p) << 3, bit);
  learn(decision, bit);
}

bool ContextMixingModel::decode(RangeDecoder& decoder, std::uint32_t decision) {
  const std::uint32_t p = predict(decision);
  const bool bit = decoder.decode_binary((4096 - p) << 3);
  learn(decision, bit);
  return bit;
}

}  // namespace ps
