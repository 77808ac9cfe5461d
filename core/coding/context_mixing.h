#pragma once
// Context mixing for short symbol sequences coded as chains of binary decisions.
//
// The dissertation codes Face Fixer's labels with an order-3 adaptive arithmetic coder (section
// 3.2): one table per combination of the three preceding labels. On its 2.5k-vertex polygon
// meshes that leaves the coder blind to longer structure: a row of quads repeats "F4 R F4 R" for
// as long as the row, and models such as the galleon repeat whole parts. This model predicts
// each binary decision from several history lengths at once (orders 1, 2, 3, 4, 6, 8, 12, 16
// and 24 symbols) and mixes their predictions in the logistic domain with weights learnt
// online (the PAQ family's approach, Mahoney 2005):
//
//   p = squash(sum_i w_i * stretch(p_i)),   w_i += rate * (bit - p) * stretch(p_i)
//
// so an order that predicts well gains weight and a young, unreliable one stays near zero
// (an unseen context predicts 1/2, stretch 0, and so adds nothing).
//
// Everything is integer arithmetic with fixed tables, so both sides compute identical
// probabilities on every platform: the parameters below are part of the bitstream format of
// whoever uses the model (connectivity revision 2).
//
// Per context and decision an adaptive probability (16 bits) with a count: it moves by
// 1 / (n + 1.5) of its error after its n-th bit, n capped at kCountLimit, so a new context
// learns as fast as a frequency count and an old one keeps tracking a drifting source.
// Orders whose contexts fit the table are indexed exactly, longer ones hashed.

#include <array>
#include <cstdint>
#include <vector>

#include "core/coding/range_coder.h"

namespace ps {

class ContextMixingModel {
 public:
  static constexpr std::array<std::uint32_t, 9> kOrders = {1, 2, 3, 4, 6, 8, 12, 16, 24};
  static constexpr std::uint32_t kMaxSymbols = 16, kMaxDecisions = 16;

  // symbol_count in [2, 16]; decisions: the binary decisions per symbol (inner nodes of the
  // caller's tree, at most 16); expected_symbols sizes the hashed tables (at most 2^18
  // contexts per order, 2^10 at least, whatever the caller claims: a hostile count cannot
  // make it allocate more than that).
  ContextMixingModel(std::uint32_t symbol_count, std::uint32_t decisions, std::uint64_t expected_symbols);

  // One decision of the current symbol: `decision` names the caller's node, `bit` its side.
  void encode(RangeEncoder& encoder, std::uint32_t decision, bool bit);
  bool decode(RangeDecoder& decoder, std::uint32_t decision);

  // The symbol is complete: it becomes the newest entry of every context.
  void push(std::uint32_t symbol);

 private:
  static constexpr std::size_t kInputs = kOrders.size() + 1;  // the orders and a bias
  struct Counter {
    std::uint16_t p = 1u << 15;  // probability of a 1, 16 bits
    std::uint16_t n = 0;         // bits seen, capped
  };
  struct Order {
    std::vector<Counter> counters;  // contexts x decisions
    bool exact = false;             // context index = the last k symbols in base symbol_count
  };

  // Probability (12 bits, in [1, 4095]) that the decision is a 1; remembers the inputs.
  std::uint32_t predict(std::uint32_t decision);
  void learn(std::uint32_t decision, bool bit);
  void select_contexts();

  std::uint32_t symbol_count_, decisions_;
  std::uint32_t table_bits_ = 0;  // log2(contexts) of every hashed order
  std::array<Order, kOrders.size()> orders_;
  std::array<std::uint32_t, kOrders.size()> context_{};  // per order, the current context's row
  // The last 32 symbols, 4 bits each: the newest 16 in recent_ (newest lowest), then older_.
  std::uint64_t recent_ = 0, older_ = 0;
  std::vector<std::array<std::int32_t, kInputs>> weights_;  // per decision, 16 fractional bits
  std::array<std::int32_t, kInputs> stretched_{};
  std::uint32_t p_ = 2048;
};

}  // namespace ps
