// The degree coder's traversal state (dissertation sections 4.1 and 4.4, Figure 4.2): the
// boundaries of nodes with slot counts, the stack, the face being processed and the focus
// lists, shared by the encoder and the decoder so that both make exactly the same moves.
//
// Focus lists (section 4.4: "we keep track of the next 0 and the next 1 slot by organizing
// them into two cyclic linked lists"). For zero and zero_or_one the lists hold the nodes of a
// boundary with 0 slots (list 0) and with at most 1 slot (list 1) in boundary order, and each
// boundary keeps per list an ANCHOR: its last member at or before the boundary's reference
// node (the focus between faces, the node before the gap while a face is placed). Invariant:
// when a list is not empty, the focus is one of its members (the focus only ever moves to the
// nearest member). Then every insertion position is known without searching:
//  - the face chosen at the focus contains the focus, so the members inside its widened
//    focus tell where the face sits in the list;
//  - nodes that gain the threshold next to the gap go right after the anchor (and become the
//    anchor when they are before the gap);
//  - a split walks one side of the boundary completely (the lock-step walk), so the members
//    on that side form a run whose ends are the first and last members met; cutting it out
//    of the list leaves the other side's members; q's two copies go at the cut;
//  - a merge walks the stacked boundary from its focus to q, which tells where its list is
//    opened and spliced in.
// Slots only decrease and a node only leaves a list when it leaves the boundary, so every list
// operation is O(1) and the focus search "nearest counterclockwise" is one step from the anchor.
//
// For breadth_first the lists are ordered by time instead: list 0 holds the 0-slot nodes by
// the moment their slots ran out, list 1 all nodes by age (a split or merge copy of q takes
// q's age); the anchor is the oldest member. A split re-sorts the walked (smaller) side's
// members; a merge merges the two lists.

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "core/connectivity/degree_coder.h"

namespace ps::connectivity::degree {
namespace {

std::string numbered(char letter, std::uint32_t degree) {
  char text[16];
  if (degree == 0) return std::string(1, letter);
  std::snprintf(text, sizeof text, "%c%u", letter, static_cast<unsigned>(degree));
  return text;
}

[[noreturn]] void broken(const char* what) { throw std::logic_error(std::string("degree coder: ") + what); }

// Runs of 0-slot nodes are measured up to this length: enough to tell faces that share two,
// three or more edges with the boundary apart, and a bound that keeps each move O(1).
constexpr std::uint32_t kRunLimit = 8;

}  // namespace

Machine::Machine(Focus focus, TraceObserver* trace, std::span<const std::uint32_t> trace_vertices, bool keep_labels)
    : focus_(focus),
      uses_list_{focus != Focus::current, focus == Focus::zero_or_one || focus == Focus::breadth_first},
      trace_(trace),
      trace_vertices_(trace_vertices),
      keep_labels_(keep_labels || trace) {}

std::uint64_t Machine::active_slots() const { return active_ == kNoNode ? 0 : boundaries_[active_].slots; }
std::uint32_t Machine::active_nodes() const { return active_ == kNoNode ? 0 : boundaries_[active_].nodes; }
std::uint32_t Machine::focus() const { return active_ == kNoNode ? kNoNode : boundaries_[active_].focus; }

std::uint32_t Machine::stack_position_of(std::uint32_t node) const {
  const std::uint32_t b = nodes_[node].boundary;
  for (std::size_t i = 0; i < stack_.size(); ++i)
    if (stack_[stack_.size() - 1 - i] == b) return static_cast<std::uint32_t>(i);
  return kNoNode;
}

std::uint32_t Machine::new_boundary() {
  boundaries_.emplace_back();
  return static_cast<std::uint32_t>(boundaries_.size() - 1);
}

std::uint32_t Machine::new_node(std::uint32_t vertex, std::uint32_t degree, std::uint32_t slots, std::uint32_t boundary,
                                std::uint64_t age) {
  const std::uint32_t id = static_cast<std::uint32_t>(nodes_.size());
  Node node;
  node.vertex = vertex;
  node.degree = degree;
  node.slots = slots;
  node.boundary = boundary;
  node.alive = true;
  node.stamp[1] = age;
  nodes_.push_back(node);
  Boundary& b = boundaries_[boundary];
  ++b.nodes;
  b.slots += slots;
  if (trace_) changes_.push_back(BoundaryChange::add(id, trace_vertex(vertex), kNoTraceId));
  return id;
}

void Machine::remove_node(std::uint32_t node) {
  for (int l = 0; l < 2; ++l) list_remove(l, node);
  Node& n = nodes_[node];
  Boundary& b = boundaries_[n.boundary];
  --b.nodes;
  b.slots -= n.slots;
  n.alive = false;
  if (trace_) changes_.push_back(BoundaryChange::remove(node));
}

void Machine::relabel(std::uint32_t node, std::uint32_t boundary) {
  Node& n = nodes_[node];
  Boundary& from = boundaries_[n.boundary];
  Boundary& to = boundaries_[boundary];
  --from.nodes;
  from.slots -= n.slots;
  ++to.nodes;
  to.slots += n.slots;
  n.boundary = boundary;
}

void Machine::trace_slot(std::uint32_t node) {
  slot_values_.push_back(node);
  slot_values_.push_back(nodes_[node].slots);
}

void Machine::enter_lists(std::uint32_t node, bool before_gap) {
  Node& n = nodes_[node];
  Boundary& b = boundaries_[n.boundary];
  for (int l = 0; l < 2; ++l) {
    if (!uses_list(l) || n.in_list[l] || n.sealed || !qualifies(l, n.slots)) continue;
    if (focus_ == Focus::breadth_first) {
      ordered_insert(l, n.boundary, node);
    } else {
      list_insert_after(l, n.boundary, b.anchor[l], node);
      if (before_gap) b.anchor[l] = node;
    }
  }
}

// --- lists ---------------------------------------------------------------------------------

void Machine::list_insert_after(int l, std::uint32_t boundary, std::uint32_t anchor, std::uint32_t node) {
  Boundary& b = boundaries_[boundary];
  Node& n = nodes_[node];
  if (n.in_list[l]) broken("node already listed");
  n.in_list[l] = true;
  ++b.members[l];
  if (anchor == kNoNode) {
    if (b.members[l] != 1) broken("list anchor lost");
    n.list_next[l] = n.list_prev[l] = node;
    b.anchor[l] = node;
    return;
  }
  const std::uint32_t after = nodes_[anchor].list_next[l];
  n.list_prev[l] = anchor;
  n.list_next[l] = after;
  nodes_[anchor].list_next[l] = node;
  nodes_[after].list_prev[l] = node;
}

void Machine::list_remove(int l, std::uint32_t node) {
  Node& n = nodes_[node];
  if (!n.in_list[l]) return;
  Boundary& b = boundaries_[n.boundary];
  n.in_list[l] = false;
  if (--b.members[l] == 0) {
    b.anchor[l] = kNoNode;
    return;
  }
  const std::uint32_t before = n.list_prev[l], after = n.list_next[l];
  nodes_[before].list_next[l] = after;
  nodes_[after].list_prev[l] = before;
  if (b.anchor[l] == node) b.anchor[l] = focus_ == Focus::breadth_first ? after : before;
}

// Breadth-first lists are cyclic in increasing stamp order with the anchor at the oldest.
// Insertion walks back from the newest end: new members are the newest, so it stops at once;
// copies of q are placed at q's position by the caller.
void Machine::ordered_insert(int l, std::uint32_t boundary, std::uint32_t node) {
  Node& n = nodes_[node];
  if (l == 0) n.stamp[0] = clock_++;
  Boundary& b = boundaries_[boundary];
  if (b.members[l] == 0) {
    list_insert_after(l, boundary, kNoNode, node);
    return;
  }
  const std::uint32_t oldest = b.anchor[l];
  std::uint32_t after = nodes_[oldest].list_prev[l];  // the newest
  std::uint32_t seen = 0;
  while (nodes_[after].stamp[l] > n.stamp[l] && after != oldest) {
    after = nodes_[after].list_prev[l];
    if (++seen > b.members[l]) broken("ordered list does not close");
  }
  const bool becomes_oldest = nodes_[after].stamp[l] > n.stamp[l];
  list_insert_after(l, boundary, becomes_oldest ? nodes_[oldest].list_prev[l] : after, node);
  if (becomes_oldest) b.anchor[l] = node;
}

// Makes `members` (nodes of `boundary`, not listed) the boundary's list l, sorted by stamp.
void Machine::ordered_rebuild(int l, std::uint32_t boundary, std::vector<std::uint32_t>& members) {
  std::sort(members.begin(), members.end(), [&](std::uint32_t a, std::uint32_t b) {
    return nodes_[a].stamp[l] != nodes_[b].stamp[l] ? nodes_[a].stamp[l] < nodes_[b].stamp[l] : a < b;
  });
  Boundary& b = boundaries_[boundary];
  b.members[l] = 0;
  b.anchor[l] = kNoNode;
  std::uint32_t last = kNoNode;
  for (const std::uint32_t node : members) {
    list_insert_after(l, boundary, last, node);
    last = node;
  }
}

// Cuts the run first .. last (list order, `count` members) out of the boundary's list l and
// closes it into a cycle of its own; the boundary's anchor is left to the caller.
void Machine::cut_run(int l, std::uint32_t boundary, std::uint32_t first, std::uint32_t last, std::uint32_t count) {
  Boundary& b = boundaries_[boundary];
  if (count > b.members[l]) broken("run longer than its list");
  if (count < b.members[l]) {
    const std::uint32_t before = nodes_[first].list_prev[l], after = nodes_[last].list_next[l];
    nodes_[before].list_next[l] = after;
    nodes_[after].list_prev[l] = before;
  }
  nodes_[last].list_next[l] = first;
  nodes_[first].list_prev[l] = last;
  b.members[l] -= count;
  if (b.members[l] == 0) b.anchor[l] = kNoNode;
}

// --- components ------------------------------------------------------------------------------

void Machine::start_component(std::uint32_t u, std::uint32_t du, std::uint32_t v, std::uint32_t dv) {
  if (du < 2 || dv < 2) throw Inconsistent{"a vertex of degree below 2"};
  active_ = new_boundary();
  const std::uint32_t nu = new_node(u, du, du - 1, active_, clock_++);
  boundaries_[active_].focus = nu;
  set_slots(nu, du - 1, true);
  focus_vertex_ = u;
  pending_events_ = boundary_event::start | boundary_event::grow;
  if (trace_) values_ = {du, kInitialVertexContext};
  emit('V', du, kNoTraceId, nu);

  const std::uint32_t nv = new_node(v, dv, dv - 1, active_, clock_++);
  link(nu, nv);
  link(nv, nu);
  set_slots(nv, dv - 1, false);
  pending_events_ = boundary_event::grow;
  if (trace_) values_ = {dv, kInitialVertexContext};
  emit('V', dv, kNoTraceId, nu);
  move_focus();
}

void Machine::close_boundary(bool hole, std::uint32_t trace_face) {
  Boundary& b = boundaries_[active_];
  if (b.slots != 0) broken("closing a boundary with slots");
  if (b.nodes < 3) throw Inconsistent{"a boundary without slots shorter than three"};
  const std::uint32_t degree = b.nodes;
  std::uint32_t node = b.focus;
  focus_vertex_ = nodes_[node].vertex;
  cycle_.clear();
  if (trace_) values_ = {degree, -1, degree};
  for (std::uint32_t i = 0; i < degree; ++i, node = nodes_[node].next) {
    cycle_.push_back(nodes_[node].vertex);
    if (trace_) values_.push_back(node);
  }
  for (std::uint32_t i = 0; i < degree; ++i) {
    const std::uint32_t after = nodes_[node].next;
    remove_node(node);
    node = after;
  }
  pending_events_ = boundary_event::close;
  if (!stack_.empty()) {
    pending_events_ |= boundary_event::pop;
    if (trace_) changes_.push_back(BoundaryChange::pop());
  }
  pop_or_end();
  emit(hole ? 'h' : 'f', degree, hole ? kNoTraceId : trace_face,
       active_ == kNoNode ? kNoNode : boundaries_[active_].focus);
}

void Machine::pop_or_end() {
  if (stack_.empty()) {
    active_ = kNoNode;
    return;
  }
  active_ = stack_.back();
  stack_.pop_back();
  move_focus();
}

// The nearest member counterclockwise from the focus is its anchor, the last member at or
// before it: boundaries run clockwise around the processed region, so counterclockwise is
// backwards. (Figure 4.3 fixes this: after (e) the focus moves from the exit past the end's
// 1-slot vertex to the 1-slot vertex behind it, and (g)'s and (j)'s context averages 3.5 and
// 3.6 are those of the faces found that way.)
//
// One refinement for 0-slot nodes: of the nearest one counterclockwise and its neighbour in
// the list, the one in the longer run of consecutive 0-slot nodes goes first (ties:
// counterclockwise). A run of r such nodes is a face that shares r + 1 edges with the
// boundary; filling it later lets a neighbour pinch it off with a split ("a split operation
// can pinch off parts of the boundary ... as small as a single unprocessed face", 4.4). On
// the shared meshes this cuts triceratops' splits from 36 to 24 and lowers every rate but
// skyscraper's (by up to 0.2 bpv: trumpet).
void Machine::move_focus() {
  Boundary& b = boundaries_[active_];
  // How many 0-slot nodes in a row, this one included, counted up to kRunLimit.
  const auto zero_run = [&](std::uint32_t n) {
    std::uint32_t length = 1;
    for (std::uint32_t x = nodes_[n].prev; length < kRunLimit && nodes_[x].slots == 0 && x != n; x = nodes_[x].prev)
      ++length;
    for (std::uint32_t x = nodes_[n].next; length < kRunLimit && nodes_[x].slots == 0 && x != n; x = nodes_[x].next)
      ++length;
    return length;
  };
  const auto nearest = [&](int l) {
    const std::uint32_t back = b.anchor[l];  // breadth_first: the oldest
    if (l != 0 || focus_ == Focus::breadth_first || b.members[0] < 2) return back;
    // The 0-slot runs: the next member counterclockwise when the focus itself is one, else
    // the nearest clockwise, wins only with a longer run.
    const std::uint32_t other = back == b.focus ? nodes_[back].list_prev[0] : nodes_[back].list_next[0];
    return zero_run(other) > zero_run(back) ? other : back;
  };
  switch (focus_) {
    case Focus::current: return;
    case Focus::zero:
      if (b.members[0] == 0) return;
      b.focus = b.anchor[0] = nearest(0);
      return;
    case Focus::zero_or_one:
      if (b.members[0] > 0) {
        b.focus = b.anchor[0] = b.anchor[1] = nearest(0);
      } else if (b.members[1] > 0) {
        b.focus = b.anchor[1] = nearest(1);
      }
      return;
    case Focus::breadth_first:
      if (b.members[0] > 0 || b.members[1] > 0) b.focus = nearest(b.members[0] > 0 ? 0 : 1);  // none: all sealed
      return;
  }
}

// --- one face ------------------------------------------------------------------------------

Chain Machine::widen() const {
  const Boundary& b = boundaries_[active_];
  if (b.slots == 0) broken("widening a boundary without slots");
  Chain chain;
  std::uint32_t start = b.focus, end = nodes_[b.focus].next;
  std::uint32_t walked = 0;
  while (nodes_[start].slots == 0) {
    start = nodes_[start].prev;
    if (++walked > b.nodes) broken("widening does not stop");
  }
  while (nodes_[end].slots == 0) {
    end = nodes_[end].next;
    if (++walked > b.nodes) broken("widening does not stop");
  }
  if (start == end) throw Inconsistent{"a boundary with slots at one node only"};
  chain.start = start;
  chain.end = end;
  for (std::uint32_t node = start;; node = nodes_[node].next) {
    ++chain.width;
    chain.degree_sum += nodes_[node].degree;
    if (node == end) break;
  }
  chain.context = face_context(chain.degree_sum, chain.width);
  return chain;
}

void Machine::begin_face(const Chain& chain, std::uint32_t degree, bool hole, std::uint32_t trace_face) {
  if (degree < chain.width || degree < 3) throw Inconsistent{"a face smaller than its focus"};
  Boundary& b = boundaries_[active_];
  focus_vertex_ = nodes_[b.focus].vertex;
  face_degree_ = degree;
  face_hole_ = hole;
  remaining_ = degree - chain.width;
  cycle_.clear();
  free_.clear();
  if (trace_) values_ = {degree, chain.context, chain.width};
  ++mark_;
  for (std::uint32_t node = chain.start;; node = nodes_[node].next) {
    cycle_.push_back(nodes_[node].vertex);
    if (trace_) values_.push_back(node);
    if (node != chain.start && node != chain.end) nodes_[node].mark = mark_;
    if (node == chain.end) break;
  }

  // Where the face sits in each boundary-order list (see the top of this file): the anchor
  // after the widened focus is gone is the last member at or before `start`.
  std::uint32_t anchor[2] = {kNoNode, kNoNode};
  if (focus_ != Focus::breadth_first) {
    for (int l = 0; l < 2; ++l) {
      if (!uses_list(l) || b.members[l] == 0) continue;
      std::uint32_t first = kNoNode;
      for (std::uint32_t node = chain.start;; node = nodes_[node].next) {
        if (nodes_[node].in_list[l]) {
          first = node;
          break;
        }
        if (node == chain.end) break;
      }
      if (first == kNoNode) broken("focus list without the focus");
      if (first == chain.start) {
        anchor[l] = first;
        continue;
      }
      // The member before the first one inside the focus; if that is inside too, every
      // member is, and the list empties.
      const std::uint32_t candidate = nodes_[first].list_prev[l];
      anchor[l] = nodes_[candidate].mark == mark_ ? kNoNode : candidate;
    }
  }
  for (std::uint32_t node = nodes_[chain.start].next; node != chain.end;) {
    const std::uint32_t after = nodes_[node].next;
    remove_node(node);
    node = after;
  }
  link(chain.start, chain.end);
  if (focus_ != Focus::breadth_first)
    for (int l = 0; l < 2; ++l)
      if (uses_list(l)) b.anchor[l] = b.members[l] == 0 ? kNoNode : anchor[l];
  current_ = chain.start;
  gap_end_ = chain.end;
  b.focus = current_;
  unseal(chain.start);  // its outgoing edge is now the face's gap
  set_slots(chain.start, nodes_[chain.start].slots - 1, true);
  set_slots(chain.end, nodes_[chain.end].slots - 1, false);
  pending_events_ = chain.width > 2 ? boundary_event::shrink : 0;
  emit(hole ? 'H' : 'F', degree, hole ? kNoTraceId : trace_face, current_);
}

bool Machine::seal(const Chain& chain) {
  Boundary& b = boundaries_[active_];
  // The first unsealed node after the chain, going forward (nodes from chain.end on).
  std::uint32_t n = chain.end;
  for (std::uint32_t walked = 0; n != chain.start && nodes_[n].sealed; n = nodes_[n].next)
    if (++walked > b.nodes) broken("sealed walk does not stop");
  if (n == chain.start) return false;
  for (std::uint32_t node = chain.start; node != chain.end; node = nodes_[node].next) {
    nodes_[node].sealed = true;
    for (int l = 0; l < 2; ++l) list_remove(l, node);
  }
  b.focus = n;
  move_focus();
  if (nodes_[b.focus].sealed) broken("focus on a sealed edge");
  focus_vertex_ = nodes_[b.focus].vertex;
  return true;
}

std::uint32_t Machine::add(std::uint32_t vertex, std::uint32_t degree) {
  if (remaining_ == 0) throw Inconsistent{"more free vertices than the face has"};
  if (degree < 2) throw Inconsistent{"a vertex of degree below 2"};
  const std::uint32_t node = new_node(vertex, degree, degree - 2, active_, clock_++);
  link(current_, node);
  link(node, gap_end_);
  set_slots(node, degree - 2, true);
  current_ = node;
  boundaries_[active_].focus = node;
  --remaining_;
  free_.push_back(vertex);
  if (trace_) values_ = {degree, vertex_context(face_degree_, face_hole_)};
  pending_events_ = boundary_event::grow;
  emit('V', degree, kNoTraceId, current_);
  return node;
}

void Machine::end_face() {
  if (remaining_ != 0) broken("face ended early");
  for (auto v = free_.rbegin(); v != free_.rend(); ++v) cycle_.push_back(*v);
  boundaries_[active_].focus = current_;
  move_focus();
}

// --- splits and merges ---------------------------------------------------------------------

// Walks forward from the face's end and backward from the node before its gap, one node each
// in turn, until one of them reaches the target (by node, or by the slot offset counted from
// the end). The side walked is the smaller part, give or take one node.
Target Machine::walk_split(std::uint32_t node, std::uint32_t k, std::uint32_t offset, bool by_node) {
  const Boundary& b = boundaries_[active_];
  Target side[2];  // 0: forward, 1: backward
  walked_.clear();
  other_walked_.clear();
  std::vector<std::uint32_t>* lists[2] = {&walked_, &other_walked_};
  const auto note = [&](int s, std::uint32_t n) {
    Target& t = side[s];
    ++t.walked_nodes;
    t.walked_slots += nodes_[n].slots;
    for (int l = 0; l < 2; ++l) {
      if (!nodes_[n].in_list[l]) continue;
      if (t.first_member[l] == kNoNode) t.first_member[l] = n;
      t.last_member[l] = n;
      ++t.member_count[l];
    }
    lists[s]->push_back(n);
  };
  const std::uint64_t total = b.slots;
  std::uint32_t f = gap_end_, g = current_;
  int found = -1;
  std::uint32_t q = kNoNode;
  std::uint64_t before_q = 0;  // slots counted ahead of q in the coded direction
  for (std::uint32_t steps = 0; found < 0; ++steps) {
    if (steps > b.nodes) broken("split walk does not stop");
    const std::uint64_t sf = side[0].walked_slots;
    if (by_node ? f == node : offset < sf + nodes_[f].slots) {
      found = 0;
      q = f;
      before_q = sf;
      break;
    }
    note(0, f);
    f = nodes_[f].next;
    const std::uint64_t sb = side[1].walked_slots;
    if (by_node ? g == node : offset + sb + nodes_[g].slots >= total) {
      found = 1;
      q = g;
      before_q = total - sb - nodes_[g].slots;
      break;
    }
    note(1, g);
    g = nodes_[g].prev;
  }
  Target t = side[found];
  if (found == 1) walked_.swap(other_walked_);
  t.forward = found == 0;
  t.node = q;
  t.range = static_cast<std::uint32_t>(total);
  if (by_node) {
    t.k = k;
    t.offset = static_cast<std::uint32_t>(before_q + k - 1);
  } else {
    t.offset = offset;
    t.k = static_cast<std::uint32_t>(offset - before_q + 1);
  }
  if (q == current_ || q == gap_end_) throw Inconsistent{"a split at a vertex of the face itself"};
  return t;
}

Target Machine::locate_split(std::uint32_t offset) {
  if (offset >= active_slots()) throw Inconsistent{"split offset beyond the boundary's slots"};
  return walk_split(kNoNode, 0, offset, false);
}

Target Machine::split_target(std::uint32_t node, std::uint32_t k) {
  if (!on_active(node) || k < 1 || k > nodes_[node].slots) broken("split target off the active boundary");
  return walk_split(node, k, 0, true);
}

// The face ran into q's first free edge: it continues backwards along the boundary from
// current_ over nodes with 0 slots (removing them) to the first node with a slot, which it
// takes. Every node it runs over is one of the face's vertices.
void Machine::run_backwards(Joined& joined) {
  std::uint32_t c = current_;
  for (;;) {
    if (c == gap_end_) throw Inconsistent{"a face running into its own end"};
    if (remaining_ == 0) throw Inconsistent{"a face running along the boundary past its degree"};
    --remaining_;
    free_.push_back(nodes_[c].vertex);
    joined.run.push_back(c);
    if (nodes_[c].slots > 0) break;
    const std::uint32_t p = nodes_[c].prev;
    remove_node(c);
    link(p, gap_end_);
    c = p;
  }
  current_ = c;
  boundaries_[active_].focus = c;
  unseal(c);  // its outgoing edge is now the face's gap
  set_slots(c, nodes_[c].slots - 1, true);
}

Joined Machine::split(const Target& t) {
  const std::uint32_t q = t.node, k = t.k, s = nodes_[q].slots;
  if (k < 1 || k > s) throw Inconsistent{"a split at a vertex without that slot"};
  if (remaining_ == 0) throw Inconsistent{"more free vertices than the face has"};
  const std::uint32_t c = current_, e = gap_end_;
  const std::uint32_t before_q = nodes_[q].prev;
  if (k == 1 && before_q == e) throw Inconsistent{"a face running into its own end"};
  const std::uint32_t old = active_;
  const std::uint32_t fresh = new_boundary();
  const std::uint32_t side_a = t.forward ? old : fresh;  // holds c, keeps q; goes on the stack
  const std::uint32_t side_b = t.forward ? fresh : old;  // holds e and the face's gap

  // q's copy on the face's side (k >= 2) takes q's age.
  Joined joined;
  if (k >= 2) joined.ahead = new_node(nodes_[q].vertex, nodes_[q].degree, k - 2, side_b, nodes_[q].stamp[1]);
  if (focus_ == Focus::breadth_first) {
    // Time-ordered lists: the walked side's members (and q, when it moves; q's copy, when it
    // goes there) are sorted into the fresh boundary's lists; a copy staying takes q's place.
    if (joined.ahead != kNoNode && !t.forward) {
      if (nodes_[q].in_list[1]) list_insert_after(1, old, q, joined.ahead);
      else ordered_insert(1, old, joined.ahead);  // q is sealed: not listed
    }
    for (int l = 0; l < 2; ++l) {
      std::vector<std::uint32_t> members;
      for (const std::uint32_t n : walked_)
        if (nodes_[n].in_list[l]) members.push_back(n);
      if (!t.forward && nodes_[q].in_list[l]) members.push_back(q);
      for (const std::uint32_t n : members) list_remove(l, n);
      if (l == 1 && joined.ahead != kNoNode && t.forward) members.push_back(joined.ahead);
      ordered_rebuild(l, fresh, members);
    }
  } else {
    for (int l = 0; l < 2; ++l) {
      if (!uses_list(l)) continue;
      Boundary& o = boundaries_[old];
      const std::uint32_t first = t.first_member[l], last = t.last_member[l], count = t.member_count[l];
      if (t.forward) {
        // The walked run (end .. before q) becomes side B's list; side A keeps the rest, q
        // included, and its anchor (the last member at or before c).
        if (count > 0) {
          cut_run(l, old, first, last, count);
          Boundary& nb = boundaries_[fresh];
          nb.members[l] = count;
          nb.anchor[l] = last;
        }
      } else {
        // The walked run (c back to after q) is side A's list, q joins it after c; side B
        // keeps the rest, anchored at the last member before q.
        const bool q_member = nodes_[q].in_list[l];
        if (q_member) list_remove(l, q);
        if (count > 0) {
          const std::uint32_t before_run = o.members[l] > count ? nodes_[last].list_prev[l] : kNoNode;
          cut_run(l, old, last, first, count);
          o.anchor[l] = o.members[l] == 0 ? kNoNode : before_run;
          Boundary& nb = boundaries_[fresh];
          nb.members[l] = count;
          nb.anchor[l] = first;
        }
        // With count == 0 side B's anchor already is the last member before q.
        if (q_member) {
          nodes_[q].in_list[l] = false;
          list_insert_after(l, fresh, boundaries_[fresh].anchor[l], q);
        }
      }
    }
  }
  for (const std::uint32_t n : walked_) relabel(n, fresh);
  if (!t.forward) relabel(q, fresh);

  link(c, q);
  set_slots(q, s - k, false);
  current_ = before_q;
  if (k >= 2) {
    link(before_q, joined.ahead);
    link(joined.ahead, e);
    current_ = joined.ahead;
  } else {
    link(before_q, e);
  }
  boundaries_[side_a].focus = c;
  boundaries_[side_b].focus = current_;
  stack_.push_back(side_a);
  active_ = side_b;
  if (trace_) changes_.push_back(BoundaryChange::push(c));
  --remaining_;
  free_.push_back(nodes_[q].vertex);
  if (k >= 2) set_slots(joined.ahead, k - 2, true);
  else run_backwards(joined);
  if (trace_) values_ = {t.offset, t.range, k};
  pending_events_ = boundary_event::split | boundary_event::push;
  emit('S', 0, kNoTraceId, current_);
  return joined;
}

std::uint64_t Machine::stacked_slots(std::uint32_t stack_position) const {
  if (stack_position >= stack_.size()) throw Inconsistent{"merge with a boundary beyond the stack"};
  return boundaries_[stack_[stack_.size() - 1 - stack_position]].slots;
}

// Walks the stacked boundary forward from its focus to the target.
Target Machine::walk_merge(std::uint32_t stack_position, std::uint32_t node, std::uint32_t k, std::uint32_t offset,
                           bool by_node) {
  if (stack_position >= stack_.size()) throw Inconsistent{"merge with a boundary beyond the stack"};
  const Boundary& b = boundaries_[stack_[stack_.size() - 1 - stack_position]];
  Target t;
  t.stack_position = stack_position;
  t.range = static_cast<std::uint32_t>(b.slots);
  std::uint32_t n = b.focus;
  std::uint64_t before = 0;
  for (std::uint32_t steps = 0;; ++steps) {
    if (steps >= b.nodes) {
      if (by_node) broken("merge target not on its boundary");
      throw Inconsistent{"merge offset beyond the boundary's slots"};
    }
    if (by_node ? n == node : offset < before + nodes_[n].slots) break;
    for (int l = 0; l < 2; ++l) {
      if (!nodes_[n].in_list[l]) continue;
      if (t.first_member[l] == kNoNode) t.first_member[l] = n;
      t.last_member[l] = n;
      ++t.member_count[l];
    }
    ++t.walked_nodes;
    t.walked_slots += nodes_[n].slots;
    before += nodes_[n].slots;
    n = nodes_[n].next;
  }
  t.node = n;
  if (by_node) {
    t.k = k;
    t.offset = static_cast<std::uint32_t>(before + k - 1);
  } else {
    t.offset = offset;
    t.k = static_cast<std::uint32_t>(offset - before + 1);
  }
  return t;
}

Target Machine::locate_merge(std::uint32_t stack_position, std::uint32_t offset) {
  return walk_merge(stack_position, kNoNode, 0, offset, false);
}

Target Machine::merge_target(std::uint32_t node, std::uint32_t k) {
  const std::uint32_t position = stack_position_of(node);
  if (position == kNoNode || k < 1 || k > nodes_[node].slots) broken("merge target not on a stacked boundary");
  return walk_merge(position, node, k, 0, true);
}

Joined Machine::merge(const Target& t) {
  if (t.stack_position >= stack_.size()) throw Inconsistent{"merge with a boundary beyond the stack"};
  const std::uint32_t other = stack_[stack_.size() - 1 - t.stack_position];
  const std::uint32_t q = t.node, k = t.k, s = nodes_[q].slots;
  if (nodes_[q].boundary != other || k < 1 || k > s) throw Inconsistent{"a merge at a vertex without that slot"};
  if (remaining_ == 0) throw Inconsistent{"more free vertices than the face has"};
  if (boundaries_[other].nodes < 2) throw Inconsistent{"a merge with a degenerate boundary"};
  const std::uint32_t c = current_, e = gap_end_, a = active_;
  const std::uint32_t before_q = nodes_[q].prev;
  Joined joined;
  if (k >= 2) joined.ahead = new_node(nodes_[q].vertex, nodes_[q].degree, k - 2, a, nodes_[q].stamp[1]);

  // The stacked boundary's list, opened just before q, goes after the active anchor, q first.
  bool q_member[2] = {false, false};
  std::uint32_t last_before_q[2] = {kNoNode, kNoNode};
  if (focus_ != Focus::breadth_first) {
    for (int l = 0; l < 2; ++l) {
      if (!uses_list(l)) continue;
      q_member[l] = nodes_[q].in_list[l];
      if (q_member[l]) list_remove(l, q);
      const Boundary& o = boundaries_[other];
      if (o.members[l] > 0) last_before_q[l] = t.last_member[l] != kNoNode ? t.last_member[l] : o.anchor[l];
    }
  }
  {
    std::uint32_t n = q, count = 0;
    const std::uint32_t total = boundaries_[other].nodes;
    do {
      relabel(n, a);
      n = nodes_[n].next;
      if (++count > total) broken("stacked boundary does not close");
    } while (n != q);
  }
  if (focus_ == Focus::breadth_first) {
    for (int l = 0; l < 2; ++l) {
      std::vector<std::uint32_t> all;
      for (const std::uint32_t from : {a, other}) {
        const Boundary& b = boundaries_[from];
        std::uint32_t n = b.anchor[l];
        for (std::uint32_t i = 0; i < b.members[l]; ++i, n = nodes_[n].list_next[l]) all.push_back(n);
      }
      for (const std::uint32_t n : all) nodes_[n].in_list[l] = false;
      boundaries_[other].members[l] = 0;
      boundaries_[other].anchor[l] = kNoNode;
      ordered_rebuild(l, a, all);
    }
    if (joined.ahead != kNoNode) {
      if (nodes_[q].in_list[1]) list_insert_after(1, a, q, joined.ahead);
      else ordered_insert(1, a, joined.ahead);  // q is sealed: not listed
    }
    set_slots(q, s - k, true);
  } else {
    for (int l = 0; l < 2; ++l) {
      if (!q_member[l]) continue;
      list_insert_after(l, a, boundaries_[a].anchor[l], q);
      boundaries_[a].anchor[l] = q;
    }
    set_slots(q, s - k, true);
    for (int l = 0; l < 2; ++l) {
      if (!uses_list(l)) continue;
      Boundary& o = boundaries_[other];
      Boundary& into = boundaries_[a];
      if (o.members[l] == 0) continue;
      const std::uint32_t last = last_before_q[l], first = nodes_[last].list_next[l];
      if (into.anchor[l] != kNoNode) {
        const std::uint32_t anchor = into.anchor[l], after = nodes_[anchor].list_next[l];
        nodes_[anchor].list_next[l] = first;
        nodes_[first].list_prev[l] = anchor;
        nodes_[last].list_next[l] = after;
        nodes_[after].list_prev[l] = last;
      }
      into.members[l] += o.members[l];
      into.anchor[l] = last;
      o.members[l] = 0;
      o.anchor[l] = kNoNode;
    }
  }

  link(c, q);
  if (k >= 2) {
    link(before_q, joined.ahead);
    link(joined.ahead, e);
    current_ = joined.ahead;
  } else {
    link(before_q, e);
    current_ = before_q;
  }
  boundaries_[a].focus = current_;
  stack_.erase(stack_.end() - 1 - t.stack_position);
  if (trace_) changes_.push_back(BoundaryChange::stack_erase(t.stack_position));
  --remaining_;
  free_.push_back(nodes_[q].vertex);
  if (k >= 2) set_slots(joined.ahead, k - 2, true);
  else run_backwards(joined);
  if (trace_) values_ = {t.stack_position, t.offset, t.range, k};
  pending_events_ = boundary_event::merge;
  emit('M', 0, kNoTraceId, current_);
  return joined;
}

// --- the trace -----------------------------------------------------------------------------

void Machine::record_step(char letter, std::uint32_t degree, std::uint32_t face, std::uint32_t gate) {
  labels_.push_back(numbered(letter, degree));
  if (!trace_) return;  // labels only (values_ stays empty without a trace)
  changes_.push_back(BoundaryChange::gate(gate == kNoNode ? kNoTraceId : gate));
  values_.insert(values_.end(), slot_values_.begin(), slot_values_.end());
  TraceStep step;
  step.label = labels_.back();
  step.values = values_;
  step.gate_from = focus_vertex_ == kNoNode ? kNoTraceId : trace_vertex(focus_vertex_);
  if (face != kNoTraceId) step.faces = {&face, 1};
  step.changes = changes_;
  step.events = pending_events_;
  trace_->step(step);
  changes_.clear();
  values_.clear();
  slot_values_.clear();
  pending_events_ = 0;
  if (trace_->wants_state()) report_state(gate);
}

void Machine::report_state(std::uint32_t gate) {
  state_active_.clear();
  state_stacked_.clear();
  state_sizes_.clear();
  const auto cycle = [&](std::uint32_t start, std::vector<std::uint32_t>& out) {
    std::uint32_t n = start;
    const std::uint32_t limit = boundaries_[nodes_[start].boundary].nodes;
    for (std::uint32_t i = 0; i < limit; ++i, n = nodes_[n].next) {
      out.push_back(trace_vertex(nodes_[n].vertex));
      if (nodes_[n].next == start) break;
    }
  };
  if (gate != kNoNode) cycle(gate, state_active_);
  for (const std::uint32_t b : stack_) {
    const std::size_t before = state_stacked_.size();
    cycle(boundaries_[b].focus, state_stacked_);
    state_sizes_.push_back(static_cast<std::uint32_t>(state_stacked_.size() - before));
  }
  trace_->state({state_active_, state_stacked_, state_sizes_});
}

}  // namespace ps::connectivity::degree
