#pragma once
// Undo and redo of the shown mesh (the reorder view's Apply). The history is a stack of meshes,
// not of permutations: the meshes are immutable and shared (the view, the statistics and the
// panels hold the same objects), so a step back is exact by construction (the very object shown
// before, attributes and all) and costs nothing to compute, while undoing a permutation would
// mean applying its inverse to the whole mesh again (O(n) with a fresh copy each time, on a
// 1M-face mesh about the time of the reorder itself). The price is memory: one mesh per applied
// step, so the stack is bounded (the oldest steps are forgotten).

#include <cstddef>
#include <memory>
#include <vector>

#include "core/mesh/mesh.h"

namespace ps::gui {

class MeshHistory {
 public:
  using Mesh = std::shared_ptr<const IndexedMesh>;
  explicit MeshHistory(std::size_t depth = 16) : depth_(depth) {}

  // `current` is being replaced: it becomes the step Undo returns to; Redo is forgotten.
  void push(Mesh current) {
    undo_.push_back(std::move(current));
    if (undo_.size() > depth_) undo_.erase(undo_.begin());
    redo_.clear();
  }
  // The mesh before `current` (which Redo then returns to), or nullptr.
  Mesh undo(Mesh current) { return step(undo_, redo_, std::move(current)); }
  Mesh redo(Mesh current) { return step(redo_, undo_, std::move(current)); }
  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  void clear() {
    undo_.clear();
    redo_.clear();
  }

 private:
  static Mesh step(std::vector<Mesh>& from, std::vector<Mesh>& to, Mesh current) {
    if (from.empty()) return nullptr;
    Mesh previous = std::move(from.back());
    from.pop_back();
    to.push_back(std::move(current));
    return previous;
  }
  std::size_t depth_;
  std::vector<Mesh> undo_, redo_;
};

}  // namespace ps::gui
