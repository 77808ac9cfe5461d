#pragma once
// An adaptive order-k model for small label alphabets, binarized (internal header).
//
// Section 3.2 codes the labels with "a simple order-3 adaptive arithmetic coder", i.e. one
// probability table per combination of the three preceding labels. With 512 to 1000 tables
// and meshes of a few thousand labels most tables see few symbols, so how fast a table learns
// decides the rate. Each table here is a binary tree over the alphabet (frequent labels near
// the root) with an adaptive BitModel per inner node: a label costs the bits of the decisions
// on its path, each learnt on its own. This adapts much faster than one multi-symbol model
// per table that starts uniform, and measured on the dissertation's polygon meshes it codes
// the same label sequences 10 to 15 % smaller (see tests/bench/bench_connectivity.cpp).
//
// Symbols can be ruled out per call (section 3.7's decoder-state knowledge): a decision whose
// one side holds only impossible symbols is not coded at all.

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <span>
#include <vector>

#include "core/coding/coding.h"

namespace ps::connectivity {

class LabelModel {
 public:
  // `tree` lists the symbols in the order the binary tree is split: each inner node splits
  // its range [begin, end) of this list at `split` (see make_* in label_model.cpp), so the
  // tree is given as the symbol order plus the split points of every node in preorder.
  struct Tree {
    std::vector<std::uint32_t> order;  // symbols in leaf order
    // Inner nodes, the root first: leaves [begin, split) go left, [split, end) right.
    struct Node {
      std::uint32_t begin, split, end;
    };
    std::vector<Node> nodes;
  };

  // How the decisions learn, by connectivity revision: BitModels with periodic updates
  // (revision 0), FastBitModels learning after every bit with an order-1 fallback for young
  // order-k contexts (revision 1), or context mixing of orders 1 to 24 (revision 2, `order`
  // unused; expected_labels sizes its tables).
  enum class Adaptation : std::uint8_t { periodic, per_bit, mixing };
  LabelModel(std::uint32_t symbol_count, unsigned order, Tree tree, Adaptation adaptation = Adaptation::periodic,
             std::uint64_t expected_labels = 0);

  // `allowed` (bit s = symbol s possible) defaults to everything.
  void encode(RangeEncoder& encoder, std::uint32_t symbol, std::uint64_t allowed = ~0ull);
  std::uint32_t decode(RangeDecoder& decoder, std::uint64_t allowed = ~0ull);

  // A tree that peels symbols off one at a time in the given order (most frequent first),
  // the last two sharing a node.
  static Tree chain(std::initializer_list<std::uint32_t> order);

 private:
  struct Links {
    std::uint32_t left, right;            // child node, or kLeaf
    std::uint64_t left_mask, right_mask;  // symbols on each side
  };
  static constexpr std::uint32_t kLeaf = 0xFFFFFFFFu;

  std::size_t context_base() const { return std::size_t(context_) * tree_.nodes.size(); }
  template <typename Code>
  void walk_encoding(std::uint32_t symbol, std::uint64_t allowed, Code&& code);
  template <typename Decide>
  std::uint32_t walk_decoding(std::uint64_t allowed, Decide&& decide);
  void push(std::uint32_t symbol) {
    context_ = (context_ * symbol_count_ + symbol) % context_count_;
    last_ = symbol;
    if (mixing_) mixing_->push(symbol);
  }

  std::uint32_t symbol_count_;
  std::uint32_t context_count_;
  Tree tree_;
  std::vector<std::uint32_t> leaf_of_;  // symbol -> position in tree_.order
  std::vector<Links> links_;
  std::vector<BitModel> models_;      // revision 0
  std::vector<FastBitModel> fast_;    // revision 1
  std::vector<FastBitModel> fast_low_;  // revision 1: order-1 decisions, while order 3 is young
  std::unique_ptr<ContextMixingModel> mixing_;  // revision 2
  std::uint32_t last_ = 0;
  std::uint32_t context_ = 0;
};

}  // namespace ps::connectivity
