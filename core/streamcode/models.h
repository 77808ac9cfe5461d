#pragma once
// The streaming coder's adaptive models and its shared syntax helpers (chapters-5-9 brief
// sections 4.2-4.4): op symbols in the context of the previous op, cache / index location,
// per-corner finalization in (open edges, use count) contexts, grid predictions and wrapped
// correctors. Encoder and decoder each own one Models and use it in the same order.

#include <array>
#include <cstdint>
#include <vector>

#include "core/coding/coding.h"
#include "core/geometry/corrector_coder.h"
#include "core/geometry/normal_axis.h"
#include "core/streamcode/boundary.h"
#include "core/streamcode/positions.h"

namespace ps::streamcode {

enum Op : std::uint32_t { kStart = 0, kAdd, kJoin, kFill, kLone, kFinalize, kOpCount };
// A polygon corner after c2: along the boundary, new, or another old vertex.
enum Next : std::uint32_t { kAlong = 0, kNew, kOld, kNextCount };

inline constexpr std::uint32_t kMaxDegree = 65536;
inline constexpr std::uint32_t kEdgeMiss = 2 * kCacheSlots;  // edge symbol: c0 slot s, c1 slot s, miss
inline constexpr std::uint32_t kCacheMiss = kCacheSlots;

// The edge symbol's class, the context of the next one: c0 in slot 0..3, c0 further, c1 in slot
// 0..3, c1 further, miss (strips alternate between a few of these).
inline constexpr int kEdgeClasses = 11;
inline int edge_class(std::uint32_t symbol) {
  if (symbol >= kEdgeMiss) return 10;
  const int slot = static_cast<int>(symbol % kCacheSlots), base = symbol < kCacheSlots ? 0 : 5;
  return base + (slot < 4 ? slot : 4);
}

inline int corner_class(std::size_t corner) { return corner < 2 ? static_cast<int>(corner) : 2; }
inline int degree_class(std::uint32_t degree) { return degree <= 3 ? 0 : degree == 4 ? 1 : 2; }

struct Models {
  Models();
  // Version 4 (the default): the op's context also holds the previous edge symbol's class (a
  // strip's turn says whether the next face continues it), the edge symbol's the face's op
  // (ADD, JOIN, FILL: a fan closing with FILL touches other slots than a strip growing by
  // ADD), and an active index's width the previous index's width. igea in its strip order:
  // edge symbols 1.27 -> 0.90 bits per face. Versions 2-3 use the first entry of each new
  // dimension only.
  bool wide_contexts = true;
  // The wide tables are made on first use (core/coding's LazyModelTable): a stream uses a few.
  // [previous op][the op before][previous edge class]
  LazyModelTable<SymbolModel> op{kOpCount * kOpCount * kEdgeClasses, SymbolModel(kOpCount)};
  std::vector<EscapeIntegerModel> degree;  // [previous degree class], n - 3
  BitModel old_flag[3][3];                 // START: [corner class][previous corner: new, old, none]
  // [previous op][previous edge class][op - ADD]
  LazyModelTable<SymbolModel> edge{kOpCount * kEdgeClasses * 3, SymbolModel(kEdgeMiss + 1)};
  std::vector<SymbolModel> cache;          // [op][corner class]
  std::vector<SymbolModel> next;           // [op][last corner?]
  BitModel final_bit[4][15];               // [min(open edges, 3)][min(uses, 14)]
  BitModel lone_final;
  // Active indices: the bit width of their distance from the newest, per op coding it and
  // (version 4) the previous index's width: misses come in runs from one region of the active
  // order (bun_zipper BFS -8 % index bits, igea -6 %).
  static constexpr std::uint32_t kIndexWidths = 33;
  LazyModelTable<SymbolModel> index_width{kOpCount * kIndexWidths, SymbolModel(kIndexWidths)};
  std::uint32_t previous_index_width = 0;
  SymbolModel& index_model() {
    return index_width[previous_op * kIndexWidths + (wide_contexts ? previous_index_width : 0)];
  }
  geometry::CorrectorCoder correctors;
  // One parallelogram per position here: no spread context (core/geometry's SPREAD).
  static constexpr geometry::CorrectorCoder::Spreads kOnePrediction{};
  // Version 5, lossy modes: core/geometry's normal axis for parallelogram predictions (ADD: the
  // across triangle's plane, class ACROSS from one; polygon corners: the three corners before,
  // class WITHIN).
  bool normal_axis = true;
  geometry::NormalAxisChooser normal_axes;
  // The normal axis of a position predicted by `rule` in the triangle of `corners` (nullptr:
  // none; the plane is only computed when the stream uses the normal axis), and learning from
  // its correctors d once coded.
  static geometry::NormalAxisChooser::Class axis_class(geometry::Rule rule) {
    return rule == geometry::Rule::within ? geometry::NormalAxisChooser::kWithin : geometry::NormalAxisChooser::kAcrossOne;
  }
  geometry::NormalAxis axis_for(const Positions& positions, const PlaneCorners* corners, geometry::Rule rule) const {
    if (!normal_axis || !corners) return {};
    const geometry::PlaneTriangle plane = positions.plane(*corners);
    return normal_axes.axis_for(&plane, 1, axis_class(rule));
  }
  void learn_axis(geometry::Rule rule, const geometry::NormalAxis& axis, const std::array<std::int64_t, 3>& d) {
    normal_axes.learn(axis_class(rule), axis, d);
  }

  // Version 6, mode 1: the block positions' models (core/geometry's revision 3 rules: the
  // normal axis, ACROSS and WITHIN selection), continuing from block to block.
  geometry::GridCoder block_positions{3};

  Op previous_op = kStart, op_before = kStart;
  int previous_edge = kEdgeClasses - 1;
  int previous_degree = 0;
  Grid last_position{};

  SymbolModel& op_model() {
    return op[(previous_op * kOpCount + op_before) * kEdgeClasses + (wide_contexts ? previous_edge : 0)];
  }
  void push_op(Op o) {
    op_before = previous_op;
    previous_op = o;
  }
  // `face_op` is ADD, JOIN or FILL (START faces have no edge symbol).
  SymbolModel& edge_model(Op previous, Op face_op) {
    return edge[(previous * kEdgeClasses + previous_edge) * 3 + (wide_contexts ? face_op - kAdd : 0)];
  }
  EscapeIntegerModel& degree_model() { return degree[previous_degree]; }
  SymbolModel& cache_model(Op o, std::size_t corner) { return cache[o * 3 + corner_class(corner)]; }
  SymbolModel& next_model(Op o, bool last) { return next[o * 2 + (last ? 1 : 0)]; }
  BitModel& final_model(const Vertex& v, std::uint32_t open) {
    return final_bit[open < 3 ? open : 3][v.uses < 14 ? v.uses : 14];
  }
};

// An active vertex by its distance from the newest end of the active set, d = count - 1 -
// index: its bit width (adaptive, Models::index_model), then the bits below the leading one
// (uniform, bounded by the count), so recently used vertices cost less than a uniform index.
void encode_active_index(RangeEncoder& encoder, Models& models, std::uint32_t index, std::uint32_t count);
// kNone when the decoded width cannot occur for `count` (damaged input).
std::uint32_t decode_active_index(RangeDecoder& decoder, Models& models, std::uint32_t count);

}  // namespace ps::streamcode
