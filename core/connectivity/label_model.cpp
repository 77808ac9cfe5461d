// Binarized adaptive order-k label model (see label_model.h).

#include "core/connectivity/label_model.h"

#include <stdexcept>

namespace ps::connectivity {
namespace {
// Revision 1's adaptation (FastBitModel): measured on the shared meshes, 4 and 1024 code the
// small polygon meshes 5 to 7 % smaller than revision 0 and keep the bunny below Table 3.3
// (a limit of 256 is 0.01 bpv better on the small meshes and 0.04 worse on the bunny).
constexpr std::uint32_t kFastIncrement = 4, kFastLimit = 1024;
// Revision 1: a decision of an order-3 context that has coded fewer than kYoung bits is coded
// with the order-1 context's model (the previous label only) instead; both learn every bit.
// Most of the 512 order-3 tables see a handful of labels on the small meshes: galleon 2.741 ->
// 2.661, beethoven 3.095 -> 3.001 bpv (triceratops 2.224 -> 2.233); thresholds 2, 3, 8 and 16
// measured 7.901, 7.904, 7.913 and 7.971 summed over the three, 4 gives 7.895.
constexpr std::uint32_t kYoung = 4;
}  // namespace

LabelModel::LabelModel(std::uint32_t symbol_count, unsigned order, Tree tree, Adaptation adaptation,
                       std::uint64_t expected_labels)
    : symbol_count_(symbol_count), tree_(std::move(tree)) {
  if (symbol_count < 2 || symbol_count > 64 || tree_.order.size() != symbol_count || tree_.nodes.size() + 1 != symbol_count)
    throw std::logic_error("label model: the tree must have every symbol once");
  context_count_ = 1;
  for (unsigned i = 0; i < order; ++i) context_count_ *= symbol_count;
  leaf_of_.assign(symbol_count, kLeaf);
  for (std::uint32_t i = 0; i < symbol_count; ++i) leaf_of_[tree_.order[i]] = i;
  for (const std::uint32_t leaf : leaf_of_)
    if (leaf == kLeaf) throw std::logic_error("label model: a symbol is missing from the tree");
  const auto node_of = [&](std::uint32_t begin, std::uint32_t end) {
    if (end - begin < 2) return kLeaf;
    for (std::uint32_t k = 0; k < tree_.nodes.size(); ++k)
      if (tree_.nodes[k].begin == begin && tree_.nodes[k].end == end) return k;
    throw std::logic_error("label model: the tree has a gap");
  };
  const auto mask = [&](std::uint32_t begin, std::uint32_t end) {
    std::uint64_t bits = 0;
    for (std::uint32_t i = begin; i < end; ++i) bits |= 1ull << tree_.order[i];
    return bits;
  };
  for (const Tree::Node& node : tree_.nodes)
    links_.push_back({node_of(node.begin, node.split), node_of(node.split, node.end), mask(node.begin, node.split),
                      mask(node.split, node.end)});
  if (tree_.nodes[0].begin != 0 || tree_.nodes[0].end != symbol_count) throw std::logic_error("label model: bad root");
  const std::size_t models = std::size_t(context_count_) * tree_.nodes.size();
  switch (adaptation) {
    case Adaptation::periodic: models_.resize(models); break;
    case Adaptation::per_bit:
      fast_.assign(models, FastBitModel(kFastIncrement, kFastLimit));
      fast_low_.assign(std::size_t(symbol_count_) * tree_.nodes.size(), FastBitModel(kFastIncrement, kFastLimit));
      break;
    case Adaptation::mixing:
      mixing_ = std::make_unique<ContextMixingModel>(symbol_count_, static_cast<std::uint32_t>(tree_.nodes.size()),
                                                     expected_labels);
      break;
  }
}

LabelModel::Tree LabelModel::chain(std::initializer_list<std::uint32_t> order) {
  Tree tree;
  tree.order = order;
  const std::uint32_t n = static_cast<std::uint32_t>(tree.order.size());
  for (std::uint32_t k = 0; k + 1 < n; ++k) tree.nodes.push_back({k, k + 1, n});
  return tree;
}

// The tree walks, shared by every adaptation: `code(node, right)` codes one decision that both
// sides can make (both children hold a possible symbol), `decide(node)` decodes one.
template <typename Code>
void LabelModel::walk_encoding(std::uint32_t symbol, std::uint64_t allowed, Code&& code) {
  const std::uint32_t leaf = leaf_of_[symbol];
  for (std::uint32_t node = 0; node != kLeaf;) {
    const bool right = leaf >= tree_.nodes[node].split;
    const Links& links = links_[node];
    if ((links.left_mask & allowed) && (links.right_mask & allowed)) code(node, right);
    node = right ? links.right : links.left;
  }
  push(symbol);
}

template <typename Decide>
std::uint32_t LabelModel::walk_decoding(std::uint64_t allowed, Decide&& decide) {
  std::uint32_t node = 0;
  for (;;) {
    const Links& links = links_[node];
    const bool left_possible = links.left_mask & allowed, right_possible = links.right_mask & allowed;
    // With nothing possible on either side (a caller's mistake) the right side is taken.
    const bool right = left_possible && right_possible ? decide(node) : !left_possible;
    const std::uint32_t child = right ? links.right : links.left;
    if (child == kLeaf) {
      const Tree::Node& n = tree_.nodes[node];
      const std::uint32_t symbol = tree_.order[right ? n.split : n.begin];
      push(symbol);
      return symbol;
    }
    node = child;
  }
}

void LabelModel::encode(RangeEncoder& encoder, std::uint32_t symbol, std::uint64_t allowed) {
  if (!(allowed >> symbol & 1)) throw std::logic_error("label model: encoding an impossible symbol");
  if (mixing_) {
    walk_encoding(symbol, allowed, [&](std::uint32_t node, bool right) { mixing_->encode(encoder, node, right); });
  } else if (!fast_.empty()) {
    FastBitModel* high = fast_.data() + context_base();
    FastBitModel* low = fast_low_.data() + std::size_t(last_) * tree_.nodes.size();
    walk_encoding(symbol, allowed, [&](std::uint32_t node, bool right) {
      if (high[node].seen() >= kYoung) {
        high[node].encode(encoder, right);
        low[node].observe(right);
      } else {
        low[node].encode(encoder, right);
        high[node].observe(right);
      }
    });
  } else {
    BitModel* models = models_.data() + context_base();
    walk_encoding(symbol, allowed, [&](std::uint32_t node, bool right) { models[node].encode(encoder, right); });
  }
}

std::uint32_t LabelModel::decode(RangeDecoder& decoder, std::uint64_t allowed) {
  if (mixing_) return walk_decoding(allowed, [&](std::uint32_t node) { return mixing_->decode(decoder, node); });
  if (!fast_.empty()) {
    FastBitModel* high = fast_.data() + context_base();
    FastBitModel* low = fast_low_.data() + std::size_t(last_) * tree_.nodes.size();
    return walk_decoding(allowed, [&](std::uint32_t node) {
      if (high[node].seen() >= kYoung) {
        const bool right = high[node].decode(decoder);
        low[node].observe(right);
        return right;
      }
      const bool right = low[node].decode(decoder);
      high[node].observe(right);
      return right;
    });
  }
  BitModel* models = models_.data() + context_base();
  return walk_decoding(allowed, [&](std::uint32_t node) { return models[node].decode(decoder); });
}

}  // namespace ps::connectivity
