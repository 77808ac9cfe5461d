#pragma once
// The indexable set of active vertices (chapters-5-9 brief section 4.1), in order of
// activation: a vertex's index is the number of active vertices activated before it, so the
// distance from the newest (what the coder codes) is small for recently activated vertices.
// SMC refills a removed slot with another element, which scrambles that order; here removal
// leaves a hole, a Fenwick tree over the holes gives ranks in O(log n), and the array is
// compacted when holes outnumber the live entries (deterministic, so both sides agree).

#include <cstdint>
#include <vector>

namespace ps::streamcode {

class ActiveSet {
 public:
  std::uint32_t size() const { return live_; }
  std::uint32_t end_position() const { return static_cast<std::uint32_t>(order_.size()); }
  // Appends `value` (a vertex slot); returns its position (valid until the next compaction,
  // which reports moves through `moved`).
  template <typename Moved>
  std::uint32_t add(std::uint32_t value, Moved&& moved) {
    if (order_.size() == tree_.size()) rebuild(moved);
    const auto position = static_cast<std::uint32_t>(order_.size());
    order_.push_back(value);  // counted in the tree at the next query (flush)
    ++live_;
    return position;
  }
  void remove(std::uint32_t position) {
    order_[position] = kHole;
    if (position < counted_) bump(position, -1);  // an entry appended since the last query costs nothing
    --live_;
  }
  // The number of live entries before `position`.
  std::uint32_t rank(std::uint32_t position) const {
    flush();
    std::int64_t sum = 0;
    for (std::size_t i = position; i > 0; i &= i - 1) sum += tree_[i - 1];
    return static_cast<std::uint32_t>(sum);
  }
  // The live entry of rank r (r < size()).
  std::uint32_t at_rank(std::uint32_t r) const {
    flush();
    std::size_t position = 0;
    std::int64_t left = r;
    for (std::size_t step = top_bit(); step > 0; step >>= 1) {
      if (position + step <= tree_.size() && tree_[position + step - 1] <= left) {
        position += step;
        left -= tree_[position - 1];
      }
    }
    return order_[position];
  }

 private:
  static constexpr std::uint32_t kHole = 0xFFFFFFFFu;
  std::size_t top_bit() const {
    std::size_t bit = 1;
    while (bit * 2 <= tree_.size()) bit *= 2;
    return tree_.empty() ? 0 : bit;
  }
  // Counts the entries appended since the last query. With move to front most entries are
  // removed again (their vertex used once more) before any index is coded, so they never cost
  // a tree update. The appended entries are one run at the end, counted in one pass like the
  // linear construction (each node passes its increase to its parent while the parent is in
  // the run; the few chains leaving it are walked up once each): O(run + log^2) per query
  // instead of a logarithmic update per entry.
  void flush() const {
    const std::size_t first = counted_, end = order_.size();
    if (first == end) return;
    carry_.assign(end - first, 0);
    for (std::size_t p = first; p < end; ++p) carry_[p - first] = order_[p] != kHole ? 1 : 0;
    for (std::size_t i = first + 1; i <= end; ++i) {  // tree nodes are 1-based
      const std::int32_t d = carry_[i - 1 - first];
      if (d == 0) continue;
      tree_[i - 1] += d;
      const std::size_t parent = i + (i & (~i + 1));
      if (parent <= end) carry_[parent - 1 - first] += d;
      else
        for (std::size_t j = parent; j <= tree_.size(); j += j & (~j + 1)) tree_[j - 1] += d;
    }
    counted_ = end;
  }
  void bump(std::size_t position, std::int32_t delta) const {
    for (std::size_t i = position + 1; i <= tree_.size(); i += i & (~i + 1)) tree_[i - 1] += delta;
  }
  // Drops the holes and sizes the tree for at least twice the live entries.
  template <typename Moved>
  void rebuild(Moved&& moved) {
    std::vector<std::uint32_t> kept;
    kept.reserve(live_);
    for (const std::uint32_t value : order_)
      if (value != kHole) {
        moved(value, static_cast<std::uint32_t>(kept.size()));
        kept.push_back(value);
      }
    order_.swap(kept);
    std::size_t capacity = 64;
    while (capacity < 2 * order_.size() + 2) capacity *= 2;
    // The tree of one count per live entry, built by the run counting of flush (linear in
    // the live entries, not in the capacity).
    tree_.assign(capacity, 0);
    counted_ = 0;
    flush();
  }

  std::vector<std::uint32_t> order_;
  mutable std::vector<std::int32_t> tree_;
  mutable std::size_t counted_ = 0;  // order_ entries before this one are in the tree
  mutable std::vector<std::int32_t> carry_;  // flush's scratch
  std::uint32_t live_ = 0;
};

}  // namespace ps::streamcode
