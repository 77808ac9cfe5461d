#pragma once
// A table of adaptive models made on first use. A coder with wide contexts (the streaming
// coder's op, edge and index contexts: about 800 models) uses only some of them on a given
// stream, and making every model up front dominated short streams (fuzzing throughput halved).
// A model made later is identical to one made at the start, because every model starts from
// the same state until it is first used: the bitstream does not change.

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace ps {

template <class Model>
class LazyModelTable {
 public:
  // `size` slots, each a copy of `fresh` when first asked for.
  LazyModelTable(std::size_t size, Model fresh) : fresh_(std::move(fresh)), slots_(size) {}

  Model& operator[](std::size_t index) {
    std::optional<Model>& slot = slots_.at(index);
    if (!slot) [[unlikely]] slot.emplace(fresh_);
    return *slot;
  }
  std::size_t size() const { return slots_.size(); }

 private:
  Model fresh_;
  std::vector<std::optional<Model>> slots_;
};

}  // namespace ps
