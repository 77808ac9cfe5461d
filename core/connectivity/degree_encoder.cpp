// Degree coding, the encoder's traversal (dissertation section 4.1, Figure 4.2): the machine
// of degree_machine.cpp driven by the mesh. The encoder knows, per boundary node, its outgoing
// boundary half-edge (whose cell, on its left, is unprocessed), and per half-edge the node it
// leaves from when it is on a boundary. A free vertex seen before is found by turning around
// it from the face's edge towards the previous vertex's side until the first boundary
// half-edge: its node's gap holds the face, and the number of turns gives q's free edge k.

#include <stdexcept>

#include "core/connectivity/degree_coder.h"

namespace ps::connectivity::degree {
namespace {

[[noreturn]] void broken(const char* what) { throw std::logic_error(std::string("degree encoder: ") + what); }

class Encoder {
 public:
  Encoder(const SurfaceComplex& complex, Focus focus, TraceObserver* trace, Numbering numbering, bool seal_holes)
      : m_(complex), trace_(trace), numbering_(numbering), machine_(focus, trace, numbering.vertices, true) {
    machine_.set_seal_holes(seal_holes);
    const std::uint32_t halfedges = m_.halfedge_count();
    prev_.assign(halfedges, kNone);
    for (std::uint32_t h = 0; h < halfedges; ++h) prev_[m_.next[h]] = h;
    degree_.assign(m_.vertex_count, 0);
    for (std::uint32_t h = 0; h < halfedges; ++h) ++degree_[m_.origin[h]];
    visited_.assign(m_.vertex_count, 0);
    done_.assign(m_.cell_count(), 0);
    node_of_.assign(halfedges, kNoNode);
  }

  Encoded run() {
    if (trace_) {
      TraceHeader header;
      header.coder = "degree";
      header.direction = TraceHeader::Direction::encode;
      header.vertex_count = numbering_.vertices.empty() ? m_.vertex_count : numbering_.vertices.size();
      header.face_count = m_.face_count;
      trace_->begin(header);
    }
    for (std::uint32_t f = 0; f < m_.face_count; ++f)
      if (!done_[f]) component(f);
    if (trace_) trace_->end();
    out_.step_labels = machine_.labels();
    return std::move(out_);
  }

 private:
  std::uint32_t face_id(std::uint32_t cell) const { return numbering_.faces.empty() ? cell : numbering_.faces[cell]; }

  void symbol(Symbol s) {
    s.step = static_cast<std::uint32_t>(machine_.trace_steps());
    out_.symbols.push_back(s);
  }
  void vertex_symbol(std::uint32_t degree, int context) {
    Symbol s;
    s.kind = Symbol::Kind::vertex;
    s.value = degree;
    s.context = static_cast<std::int8_t>(context);
    symbol(s);
  }
  void set_out(std::uint32_t node, std::uint32_t h) {
    if (out_he_.size() <= node) out_he_.resize(node + 1, kNone);
    out_he_[node] = h;
    node_of_[h] = node;
  }
  std::uint32_t out(std::uint32_t node) const { return node < out_he_.size() ? out_he_[node] : kNone; }

  void component(std::uint32_t first_face) {
    ++out_.components;
    const std::uint32_t h0 = m_.cell_start[first_face];
    const std::uint32_t u = m_.origin[h0], v = m_.target(h0);
    vertex_symbol(degree_[u], kInitialVertexContext);
    vertex_symbol(degree_[v], kInitialVertexContext);
    ++out_.symbols.back().step;  // start_component takes two steps, one per vertex
    machine_.start_component(u, degree_[u], v, degree_[v]);
    visited_[u] = visited_[v] = 1;
    // The machine numbers nodes in creation order: u's node, then v's.
    set_out(next_node_, h0);
    set_out(next_node_ + 1, SurfaceComplex::opposite(h0));
    next_node_ += 2;
    while (machine_.has_active()) {
      if (machine_.active_slots() == 0) close_boundary();
      else face();
    }
  }

  // The active boundary wraps its last face.
  void close_boundary() {
    const std::uint32_t focus = machine_.focus();
    const std::uint32_t cell = m_.cell[out(focus)];
    std::uint32_t node = focus;
    for (std::uint32_t i = 0; i < machine_.active_nodes(); ++i, node = machine_.next(node)) {
      if (m_.cell[out(node)] != cell) broken("a boundary without slots around more than one cell");
      node_of_[out(node)] = kNoNode;
    }
    if (done_[cell]) broken("last face already processed");
    done_[cell] = 1;
    Symbol s;
    s.kind = Symbol::Kind::face;
    s.implicit = true;
    s.hole = m_.is_hole(cell);
    s.near_hole = machine_.focus_sealed();
    s.value = m_.cell_size[cell];
    symbol(s);
    if (s.hole) ++out_.holes;
    machine_.close_boundary(s.hole, s.hole ? kNoTraceId : face_id(cell));
    if (!s.hole) emit_face(cell);
  }

  void emit_face(std::uint32_t cell) {
    out_.face_order.push_back(cell);
    const auto& cycle = machine_.face_cycle();
    out_.cycles.insert(out_.cycles.end(), cycle.begin(), cycle.end());
    out_.offsets.push_back(static_cast<std::uint32_t>(out_.cycles.size()));
  }

  void face() {
    const Chain chain = machine_.widen();
    const std::uint32_t cell = m_.cell[out(machine_.focus())];
    if (done_[cell]) broken("the face at the focus is processed");
    const std::uint32_t degree = m_.cell_size[cell];
    const bool hole = m_.is_hole(cell);
    const bool near_hole = machine_.near_sealed(chain);
    if (hole && machine_.seal_holes() && machine_.seal(chain)) {
      // Only the hole flag: the hole's edges stay on the boundary, marked.
      Symbol s;
      s.kind = Symbol::Kind::face;
      s.hole = true;
      s.implicit = true;
      s.near_hole = near_hole;
      s.value = degree;
      symbol(s);
      return;
    }
    // The chain's half-edges are the face's; they leave the boundary.
    for (std::uint32_t node = chain.start; node != chain.end; node = machine_.next(node)) {
      if (m_.cell[out(node)] != cell) broken("widened focus along more than one cell");
      node_of_[out(node)] = kNoNode;
    }
    std::uint32_t g = prev_[out(chain.start)];  // the face's half-edge entering `start`
    Symbol s;
    s.kind = Symbol::Kind::face;
    s.hole = hole;
    s.near_hole = near_hole;
    s.value = degree;
    s.width = chain.width;
    s.context = static_cast<std::int8_t>(chain.context);
    symbol(s);
    if (hole) ++out_.holes;
    machine_.begin_face(chain, degree, hole, hole ? kNoTraceId : face_id(cell));
    done_[cell] = 1;

    while (machine_.remaining() > 0) {
      const std::uint32_t v = m_.origin[g];
      const std::uint32_t c = machine_.current();
      Symbol op;
      op.kind = Symbol::Kind::op;
      op.stack = machine_.stack_size();
      if (!visited_[v]) {
        op.op = 0;
        symbol(op);
        vertex_symbol(degree_[v], machine_.vertex_context_now());
        visited_[v] = 1;
        const std::uint32_t node = machine_.add(v, degree_[v]);
        if (node != next_node_++) broken("node numbering out of step");
        set_out(c, SurfaceComplex::opposite(g));
        g = prev_[g];
        continue;
      }
      // Turn clockwise around v, from the face's edge towards c's side, to v's boundary
      // half-edge: the node whose gap holds this face.
      if (node_of_[g] != kNoNode) broken("face touches the boundary ahead of a free vertex");
      std::uint32_t r = m_.next[SurfaceComplex::opposite(g)];
      std::uint32_t turns = 1;
      while (node_of_[r] == kNoNode) {
        r = m_.next[SurfaceComplex::opposite(r)];
        if (++turns > degree_[v]) broken("free vertex seen before is on no boundary");
      }
      const std::uint32_t q = node_of_[r];
      const std::uint32_t slots = machine_.slots(q);
      if (turns > slots) broken("free edge beyond the node's slots");
      const std::uint32_t k = slots + 1 - turns;
      Joined joined;
      if (machine_.on_active(q)) {
        op.op = 1;
        symbol(op);
        const Target target = machine_.split_target(q, k);
        // Offsets in e's slots (first) or c's (last) are impossible.
        const std::uint32_t skip = machine_.slots(machine_.gap_end());
        Symbol split;
        split.kind = Symbol::Kind::split;
        split.value = target.offset - skip;
        split.range = target.range - skip - machine_.slots(c);
        symbol(split);
        ++out_.splits;
        joined = machine_.split(target);
      } else {
        op.op = 2;
        symbol(op);
        const Target target = machine_.merge_target(q, k);
        Symbol merge;
        merge.kind = Symbol::Kind::merge;
        merge.index = target.stack_position;
        merge.value = target.offset;
        merge.range = target.range;
        merge.stack = machine_.stack_size();
        symbol(merge);
        ++out_.merges;
        joined = machine_.merge(target);
      }
      set_out(c, SurfaceComplex::opposite(g));
      if (joined.ahead != kNoNode) {
        if (joined.ahead != next_node_++) broken("node numbering out of step");
        if (out_he_.size() <= joined.ahead) out_he_.resize(joined.ahead + 1, kNone);
      }
      g = prev_[g];  // the face's half-edge entering q
      for (const std::uint32_t node : joined.run) {
        // The face runs along the boundary: its half-edge entering the previous vertex is
        // this node's outgoing boundary half-edge.
        if (out(node) != g || m_.origin[g] != machine_.vertex(node)) broken("face does not run along the boundary");
        node_of_[g] = kNoNode;
        g = prev_[g];
      }
    }
    // The face's last edge, from the end node to the last vertex placed.
    if (m_.origin[g] != machine_.vertex(machine_.gap_end()) || m_.cell[g] != cell) broken("face does not close");
    set_out(machine_.current(), SurfaceComplex::opposite(g));
    machine_.end_face();
    if (!hole) emit_face(cell);
  }

  const SurfaceComplex& m_;
  TraceObserver* trace_;
  Numbering numbering_;
  Machine machine_;
  std::vector<std::uint32_t> prev_, degree_;
  std::vector<std::uint8_t> visited_, done_;
  std::vector<std::uint32_t> out_he_, node_of_;
  std::uint32_t next_node_ = 0;
  Encoded out_;
};

}  // namespace

Encoded encode(const SurfaceComplex& complex, Focus focus, TraceObserver* trace, Numbering numbering, bool seal_holes) {
  return Encoder(complex, focus, trace, numbering, seal_holes).run();
}

}  // namespace ps::connectivity::degree
