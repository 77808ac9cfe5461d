#pragma once
// Degree coding of polygon mesh connectivity (dissertation chapter 4): the polygonal
// generalisation of the Touma-Gotsman coder with duality prediction. Internal header.
//
// The traversal (section 4.1, Figure 4.2). One or more boundaries separate the processed
// region from the unprocessed one; a boundary is a cycle of NODES, each a boundary vertex with
// its number of SLOTS (unprocessed edges at it, in the gap between its two boundary edges). A
// vertex may be on several boundaries, or twice on one, as different nodes (after splits and
// merges). The active boundary has a FOCUS node f; the next face is the unprocessed face (or
// hole) across the boundary edge f -> next(f). It is widened backwards and forwards over
// nodes with 0 slots until there is a start slot (at node `start`) and an end slot (at
// `end`); the width is the number of nodes start .. end. Both slots are consumed, the nodes
// in between are removed, and the face's remaining degree - width FREE vertices follow, in
// order from the start slot, each one of:
//   add (V d)       a vertex not seen before, of degree d; it enters the boundary with d - 2
//                   slots;
//   split (S j)     a node q of the active boundary: the boundary splits in two. j counts
//                   slots forward from `end`: the nodes from end up to q, and k - 1 slots of q
//                   itself, where the face's edge to the previous vertex is q's k-th free edge
//                   counted from its incoming boundary edge. The part holding the previous
//                   vertex keeps q with its s - k slots beyond that edge and goes onto the
//                   stack, its focus the previous vertex; the face continues in the part
//                   holding `end`, where a copy of q keeps k - 2 slots. When k = 1 the face's next edge at q is q's incoming boundary edge:
//                   the face runs on along the boundary backwards over nodes with 0 slots
//                   (they are removed) to the first node with a slot, which it consumes;
//   merge (M i, k)  a node q of the boundary i-th from the top of the stack (a handle): the
//                   two boundaries become one; k counts slots forward from that boundary's
//                   focus to q's k-th free edge as for splits, and the same slot division and
//                   k = 1 rule apply.
// When the last free vertex is placed, the face's last edge closes it. A boundary without
// slots wraps exactly one face: its degree is the boundary length and is not coded (section
// 4.5: per component faces + holes - 1 - splits + merges face degrees are coded). The
// boundary then ends and the top of the stack, if any, becomes active. Each component starts
// with a boundary around the edge before its first face's first corner: two vertex degrees.
//
// Holes are cells of the closed complex (surface_complex.h) and are coded as marked large
// faces (4.1): a polygon/hole symbol in its own two-symbol context, and the hole's degree in
// the large-degree context.
//
// Sealed holes (option, the section 4.9 hindsight: "marking boundary edges that are adjacent
// to a hole and stopping the growth of the boundary there, as in (Gumhold and Strasser,
// 1998)"). When the face at the focus is a hole only its hole flag is coded: the machine marks
// the widened focus's edges as hole edges (sealed nodes: their outgoing edge), takes them out of
// the focus lists and moves the focus to the nearest list member, else forward to the first
// unsealed node. The hole stays unprocessed; its vertices enter through the real faces around
// it (so geometry prediction sees them next to decoded polygons), and it is coded as the
// implied last face of the boundary that wraps it in the end. A sealed node's edge can only
// belong to the hole, so it leaves the boundary with the hole; a node that becomes the node
// before a face's gap gets a new outgoing edge and is unsealed. When the active boundary has
// no unsealed edge outside the hole's chain, the hole is included as a marked large face.
// In sealed streams the hole flag has a second context, used when the widened focus touches a
// sealed edge (for a boundary's last face: when its focus edge is sealed). The header records
// the option as an extension: the most-frequent-vertex-entry field (0..8) holds 15, then the
// entry and 4 extension bits (bit 0). It is written only when the option is on and holes
// occur, so every other stream is unchanged. Measured in README.md: geometry improves, but
// connectivity costs about as much, so the option is off by default.
//
// Moving the focus (section 4.4). After a face the focus is its exit: the node just before its
// last edge (so the next face is the neighbour across that edge). Then, depending on Focus:
//   current           stay (the original Touma-Gotsman traversal);
//   zero              move to the nearest node with 0 slots counterclockwise (backwards along
//                     the boundary, which runs clockwise around the processed region);
//   zero_or_one       the nearest 0-slot node, else the nearest 1-slot node;
//   breadth_first     the oldest 0-slot node (the one whose slots ran out first), else the
//                     oldest node of the boundary: the hindsight of section 4.9.
// "Nearest" is kept exact in linear time by cyclic lists of the 0-slot nodes and of the
// nodes with at most one slot, in boundary order, with an anchor per list and boundary: the
// last member at or before the focus. Every slot change happens next to the focus or at the
// node a split or merge walks to, so every insertion position is known (degree_machine.cpp).
// After a pop the same rule runs from the popped boundary's stored focus. Between the nearest
// 0-slot node and its list neighbour the one in the longer run of 0-slot nodes wins (a face
// sharing more edges with the boundary, filled before it can be pinched off by a split).
//
// Compression (section 4.2). Face degrees in four contexts chosen by the average degree of
// the widened focus vertices (< 3.3, < 4.3, < 4.9, else), adaptive models with entries 3, 4, 5
// and an escape into a large-degree model (value degree - max(6, width); holes use it too
// with value degree - max(3, width)); entries below the focus width are disabled. Vertex
// degrees in four contexts chosen by the degree of the face that introduces the vertex (3, 4,
// 5, 6+; holes use 6+), entries 2..9 and an escape (value degree - 10); each context codes its
// entry as a chain of adaptive binary decisions, the most frequent entry first (it adapts
// faster than one nine-symbol model on meshes of a few thousand vertices: 10 to 140 bits less
// on every shared test mesh). Header bit masks disable every entry that never
// occurs (4 face bits, 9 vertex bits), say whether holes, splits and merges occur (so their
// symbols cost nothing when they do not), the most frequent vertex entry and the focus
// strategy. add/split/merge in a three-symbol context (merge disabled while the stack is
// empty). Split offsets as uniform integers in their known range (4.2.3): the slots of the
// active boundary except those of the face's own two boundary vertices (the end, whose slots
// come first, and the node before the gap, whose come last); merge indices in [0, stack
// size - 1], merge offsets in [0, that boundary's slots - 1]. The component count comes first.
//
// Connectivity revision 1 (connectivity.h) keeps all of this but codes every decision with a
// FastBitModel (learning after every bit): vertex entries as before, face entries as the same
// kind of chain (most frequent entry first, named by 2 more header bits; impossible entries
// skipped), add / split / merge as "add?" then "merge?" (only when both are possible), and the
// hole flag (degree_models.cpp).
//
// Decoding is an exact replay of the same machine. Split offsets are located by walking from
// both sides of the face in lock step, so a split costs the smaller part; merges walk the
// stacked boundary (their number is the genus).

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/coding/coding.h"
#include "core/connectivity/mesh_sections.h"
#include "core/connectivity/surface_complex.h"
#include "core/trace/trace.h"

namespace ps::connectivity::degree {

enum class Focus : std::uint8_t { current = 0, zero = 1, zero_or_one = 2, breadth_first = 3 };

inline constexpr std::uint32_t kNoNode = 0xFFFFFFFFu;

// Context of a face degree: the average degree of the widened focus vertices.
inline int face_context(std::uint64_t degree_sum, std::uint32_t width) {
  const std::uint64_t tenfold = 10 * degree_sum;
  if (tenfold < 33ull * width) return 0;
  if (tenfold < 43ull * width) return 1;
  if (tenfold < 49ull * width) return 2;
  return 3;
}
// Context of a vertex degree: the degree of the face introducing it (holes count as 6+).
inline int vertex_context(std::uint32_t face_degree, bool hole) {
  if (hole || face_degree >= 6) return 3;
  return face_degree <= 3 ? 0 : static_cast<int>(face_degree) - 3;
}
// The context of a component's first two vertex degrees.
inline constexpr int kInitialVertexContext = 1;

// The widened focus of the next face.
struct Chain {
  std::uint32_t start = kNoNode, end = kNoNode;
  std::uint32_t width = 0;
  std::uint64_t degree_sum = 0;  // of the chain's vertices
  int context = 0;               // face_context(degree_sum, width)
};

// Where a split or merge lands: the node and the free edge (1-based from its incoming
// boundary edge), and the coded offset. For splits `forward` says which walk found it.
// The node q keeps its identity on the side of the previous vertex (with s - k slots); its
// copy on the face's side is a new node.
struct Target {
  std::uint32_t node = kNoNode;
  std::uint32_t k = 0;
  std::uint32_t offset = 0;
  std::uint32_t range = 0;           // offsets are in [0, range - 1]
  std::uint32_t stack_position = 0;  // merges: from the top
  // What the walk saw: the side walked (splits: forward from the face's end, or backward from
  // the node before its gap; merges: from the stacked boundary's focus up to q), its node
  // count and slot sum, and per focus list the first and last member met and how many.
  bool forward = false;
  std::uint32_t walked_nodes = 0;
  std::uint64_t walked_slots = 0;
  std::uint32_t first_member[2] = {kNoNode, kNoNode};
  std::uint32_t last_member[2] = {kNoNode, kNoNode};
  std::uint32_t member_count[2] = {0, 0};
};

// What a split or merge did, for the encoder's half-edge bookkeeping.
struct Joined {
  std::uint32_t ahead = kNoNode;    // q's copy on the face's side, kNoNode when k = 1
  std::vector<std::uint32_t> run;   // k = 1: the nodes the face ran over backwards, in order
                                    // (the removed ones, then the node whose slot it took)
};

// Thrown by the machine when decoded symbols describe something impossible. The decoder turns
// it into a ps::Error with the stream position.
struct Inconsistent {
  const char* what;
};

// The traversal state shared by encoder and decoder: nodes, boundaries, stack, the focus
// lists, the current face, and the trace. The caller chooses vertex ids (the encoder the
// complex's vertices, the decoder new numbers in order of appearance).
class Machine {
 public:
  // trace_vertices maps the caller's vertex ids to the trace's (empty: identity). Labels are
  // kept with a trace or when asked for (statistics).
  Machine(Focus focus, TraceObserver* trace, std::span<const std::uint32_t> trace_vertices = {},
          bool keep_labels = false);
  // Holes stop boundary growth (the section 4.9 hindsight; see "Sealed holes" above).
  void set_seal_holes(bool seal) { seal_holes_ = seal; }
  bool seal_holes() const { return seal_holes_; }

  Focus focus_strategy() const { return focus_; }

  // --- components and boundaries ------------------------------------------------------------
  // A new component's initial boundary around the edge u - v; two trace steps (V du, V dv).
  void start_component(std::uint32_t u, std::uint32_t du, std::uint32_t v, std::uint32_t dv);
  bool has_active() const { return active_ != kNoNode; }
  std::uint64_t active_slots() const;
  std::uint32_t active_nodes() const;
  std::uint32_t stack_size() const { return static_cast<std::uint32_t>(stack_.size()); }
  std::uint32_t focus() const;  // the active boundary's focus node
  // The active boundary has no slots: it wraps its last face, whose degree is its length.
  // Includes it (trace face id given), ends the boundary, pops the next one if any and moves
  // its focus. Fills face_cycle().
  void close_boundary(bool hole, std::uint32_t trace_face);

  // --- one face -------------------------------------------------------------------------
  Chain widen() const;
  // The chain's cell is a hole (seal_holes only): marks its edges as hole edges, takes their
  // nodes out of the focus lists and moves the focus to an unmarked edge. Returns false, and
  // changes nothing, when the active boundary has no unmarked edge outside the chain: the hole
  // is then included as a marked large face.
  bool seal(const Chain& chain);
  // The hole flag's context in sealed streams: the widened focus next to a sealed edge (hole
  // edges come in runs), or, for a boundary's last face, its focus edge sealed.
  bool near_sealed(const Chain& chain) const {
    return nodes_[nodes_[chain.start].prev].sealed || nodes_[chain.end].sealed;
  }
  bool focus_sealed() const { return nodes_[focus()].sealed; }
  void begin_face(const Chain& chain, std::uint32_t degree, bool hole, std::uint32_t trace_face);
  std::uint32_t remaining() const { return remaining_; }   // free vertices still to come
  std::uint32_t current() const { return current_; }       // node before the face's gap
  std::uint32_t gap_end() const { return gap_end_; }       // the face's end node
  int vertex_context_now() const { return vertex_context(face_degree_, face_hole_); }
  std::uint32_t add(std::uint32_t vertex, std::uint32_t degree);  // returns the new node
  // Splits: locate by offset (decoder) or by node (encoder), then apply.
  Target locate_split(std::uint32_t offset);
  Target split_target(std::uint32_t node, std::uint32_t k);
  Joined split(const Target& target);
  // Merges with the boundary `stack_position` from the top of the stack.
  std::uint64_t stacked_slots(std::uint32_t stack_position) const;
  Target locate_merge(std::uint32_t stack_position, std::uint32_t offset);
  Target merge_target(std::uint32_t node, std::uint32_t k);  // node on a stacked boundary
  Joined merge(const Target& target);
  // After the last free vertex: closes the face, moves the focus. Fills face_cycle().
  void end_face();
  // The vertex cycle of the face just finished (start, ..., end, then the free vertices in
  // reverse processing order: the face's own orientation, from `start`).
  const std::vector<std::uint32_t>& face_cycle() const { return cycle_; }

  // --- node queries (encoder bookkeeping) ---------------------------------------------------
  std::uint32_t vertex(std::uint32_t node) const { return nodes_[node].vertex; }
  std::uint32_t slots(std::uint32_t node) const { return nodes_[node].slots; }
  std::uint32_t next(std::uint32_t node) const { return nodes_[node].next; }
  std::uint32_t prev(std::uint32_t node) const { return nodes_[node].prev; }
  bool on_active(std::uint32_t node) const { return nodes_[node].boundary == active_; }
  // Stack position (from the top) of the boundary holding the node, or kNoNode.
  std::uint32_t stack_position_of(std::uint32_t node) const;

  // Steps so far (one per label; also when no trace is kept) and their labels (when kept).
  std::size_t trace_steps() const { return steps_; }
  const std::vector<std::string>& labels() const { return labels_; }

 private:
  struct Node {
    std::uint32_t vertex = 0, degree = 0, slots = 0;
    std::uint32_t next = kNoNode, prev = kNoNode;
    std::uint32_t boundary = kNoNode;
    // Focus lists: 0 = nodes with 0 slots, 1 = nodes with at most 1 slot (boundary order);
    // for breadth_first: 0 = 0-slot nodes by the time their slots ran out, 1 = all nodes by age.
    std::uint32_t list_next[2] = {kNoNode, kNoNode};
    std::uint32_t list_prev[2] = {kNoNode, kNoNode};
    std::uint32_t mark = 0;  // scratch
    bool in_list[2] = {false, false};
    bool alive = false;
    bool sealed = false;  // the outgoing boundary edge is a known hole edge (seal_holes)
    std::uint64_t stamp[2] = {0, 0};  // breadth_first ordering keys
  };
  static_assert(sizeof(Node) == 64, "one node per cache line (the small fields are packed before the stamps)");
  struct Boundary {
    std::uint32_t focus = kNoNode;
    std::uint32_t nodes = 0;
    std::uint64_t slots = 0;
    std::uint32_t anchor[2] = {kNoNode, kNoNode};  // boundary order: last member at or before focus;
                                                   // breadth_first: the oldest member
    std::uint32_t members[2] = {0, 0};
  };

  // Which focus lists the strategy keeps, and who belongs in them (inline: asked for every
  // slot change).
  bool uses_list(int l) const { return uses_list_[l]; }
  bool qualifies(int l, std::uint32_t slots) const {
    if (l == 0) return slots == 0;
    return focus_ == Focus::breadth_first || slots <= 1;
  }
  std::uint32_t new_node(std::uint32_t vertex, std::uint32_t degree, std::uint32_t slots, std::uint32_t boundary,
                         std::uint64_t age);
  std::uint32_t new_boundary();
  void link(std::uint32_t a, std::uint32_t b) {  // inline: a few times per step
    nodes_[a].next = b;
    nodes_[b].prev = a;
    if (trace_) changes_.push_back(BoundaryChange::link(a, b));
  }
  void remove_node(std::uint32_t node);
  // Inline, a few times per step: most changes leave a node with 2 or more slots, which
  // qualifies it for no list but breadth_first's list of all nodes, so enter_lists (out of line)
  // is skipped.
  void set_slots(std::uint32_t node, std::uint32_t slots, bool before_gap) {
    Node& n = nodes_[node];
    Boundary& b = boundaries_[n.boundary];
    b.slots = b.slots - n.slots + slots;
    n.slots = slots;
    if (trace_) trace_slot(node);
    if (slots <= 1 || focus_ == Focus::breadth_first) enter_lists(node, before_gap);
  }
  // The lists the node now qualifies for and is not in (the anchor moves to it before the gap).
  void enter_lists(std::uint32_t node, bool before_gap);
  void relabel(std::uint32_t node, std::uint32_t boundary);

  // List primitives.
  void list_insert_after(int l, std::uint32_t boundary, std::uint32_t anchor, std::uint32_t node);
  void list_remove(int l, std::uint32_t node);
  void cut_run(int l, std::uint32_t boundary, std::uint32_t first, std::uint32_t last, std::uint32_t count);
  void ordered_insert(int l, std::uint32_t boundary, std::uint32_t node);  // breadth_first
  void ordered_rebuild(int l, std::uint32_t boundary, std::vector<std::uint32_t>& nodes);

  Target walk_split(std::uint32_t node, std::uint32_t k, std::uint32_t offset, bool by_node);
  Target walk_merge(std::uint32_t stack_position, std::uint32_t node, std::uint32_t k, std::uint32_t offset,
                    bool by_node);
  void move_focus();
  void unseal(std::uint32_t node) { nodes_[node].sealed = false; }
  void pop_or_end();
  void run_backwards(Joined& joined);

  // Trace helpers.
  std::uint32_t trace_vertex(std::uint32_t vertex) const {
    return trace_vertices_.empty() ? vertex : trace_vertices_[vertex];
  }
  void trace_slot(std::uint32_t node);
  // Ends a step (degree 0: a label without a number). Inline: without a trace or labels there
  // is nothing to record, and decoding ends a step for every vertex and face.
  void emit(char letter, std::uint32_t degree, std::uint32_t face, std::uint32_t gate) {
    ++steps_;
    if (trace_ || keep_labels_) record_step(letter, degree, face, gate);
    pending_events_ = 0;
  }
  void record_step(char letter, std::uint32_t degree, std::uint32_t face, std::uint32_t gate);
  void report_state(std::uint32_t gate);

  Focus focus_;
  bool uses_list_[2];  // list 0: every strategy but current; list 1: zero_or_one, breadth_first
  bool seal_holes_ = false;
  TraceObserver* trace_;
  std::span<const std::uint32_t> trace_vertices_;
  std::vector<Node> nodes_;
  std::vector<Boundary> boundaries_;
  std::vector<std::uint32_t> stack_;  // boundary ids, bottom first
  std::uint32_t active_ = kNoNode;
  std::uint64_t clock_ = 0;           // breadth_first stamps

  // The face being processed.
  std::uint32_t current_ = kNoNode, gap_end_ = kNoNode;
  std::uint32_t remaining_ = 0, face_degree_ = 0;
  bool face_hole_ = false;
  std::uint32_t focus_vertex_ = kNoNode;
  std::vector<std::uint32_t> cycle_;
  std::vector<std::uint32_t> free_;

  // Walk scratch: the nodes of the side walked, and of the other side while walking.
  std::vector<std::uint32_t> walked_, other_walked_;
  std::uint32_t mark_ = 0;

  // Trace.
  bool keep_labels_ = false;
  std::size_t steps_ = 0;
  std::vector<std::string> labels_;
  std::vector<BoundaryChange> changes_;
  std::vector<std::int64_t> values_;  // the step's values, kept for traces only
  std::vector<std::int64_t> slot_values_;
  std::uint32_t pending_events_ = 0;
  std::vector<std::uint32_t> state_active_, state_stacked_, state_sizes_;
};

// --- the symbols and their entropy coding ------------------------------------------------

// Everything the encoder's traversal decided, with the context each symbol is coded in.
struct Symbol {
  enum class Kind : std::uint8_t { vertex, face, op, split, merge };
  Kind kind = Kind::vertex;
  bool hole = false;           // face: a hole
  bool implicit = false;       // face: the last face of a boundary (only the hole flag is coded)
  bool near_hole = false;      // face, sealed streams: the hole flag's context (Machine::near_sealed)
  std::uint8_t op = 0;         // op: 0 add, 1 split, 2 merge
  std::int8_t context = 0;     // vertex, face: context
  std::uint32_t value = 0;     // vertex, face: degree; split: offset; merge: offset
  std::uint32_t width = 0;     // face: focus width
  std::uint32_t range = 0;     // split, merge: offsets in [0, range - 1]
  std::uint32_t index = 0;     // merge: stack position
  std::uint32_t stack = 0;     // op, merge: stack size
  std::uint32_t step = 0;      // the trace step the symbol belongs to
};

// The header: which entries occur, and the focus strategy.
struct Header {
  std::uint32_t face_mask = 0;    // bits 0..2: face degrees 3, 4, 5; bit 3: 6 or more
  std::uint32_t vertex_mask = 0;  // bits 0..7: vertex degrees 2..9; bit 8: 10 or more
  std::uint32_t vertex_mode = 0;  // the most frequent of those entries
  std::uint32_t face_mode = 0;    // the most frequent face entry (revision 1; 0 before)
  bool holes = false, splits = false, merges = false;
  bool seal_holes = false;  // holes stop boundary growth (written only when holes occur)
  Focus focus = Focus::zero_or_one;
  std::uint32_t components = 0;
  static Header of(std::span<const Symbol> symbols, Focus focus, std::uint32_t components, bool seal_holes = false);
};

class Models;  // degree_models.cpp

class SymbolCoder {
 public:
  // corners: the mesh's corner count (the container's), which bounds every degree.
  // revision: the connectivity revision (connectivity.h), which chooses the models.
  SymbolCoder(const Header& header, std::uint64_t corners, std::uint8_t revision);
  ~SymbolCoder();
  const Header& header() const { return header_; }

  void encode(RangeEncoder& encoder, const Symbol& symbol);
  // Decoding: each returns the value; throws Inconsistent when nothing can be decoded.
  std::uint32_t decode_vertex(RangeDecoder& decoder, int context);
  bool decode_hole(RangeDecoder& decoder, bool near_hole = false);
  std::uint32_t decode_face(RangeDecoder& decoder, int context, std::uint32_t width, bool hole);
  std::uint8_t decode_op(RangeDecoder& decoder, std::uint32_t stack_size);

 private:
  Header header_;
  Models* models_;
};
void write_header(RangeEncoder& encoder, const Header& header, std::uint8_t revision);
Header read_header(RangeDecoder& decoder, std::uint8_t revision);  // throws Inconsistent

// --- the two passes ------------------------------------------------------------------------

struct Numbering {
  std::span<const std::uint32_t> vertices;  // complex vertex -> reported vertex (empty: identity)
  std::span<const std::uint32_t> faces;     // complex face -> reported face
};

struct Encoded {
  std::vector<Symbol> symbols;
  std::vector<std::uint32_t> face_order;  // faces (cells) in the order they were included
  std::vector<std::uint32_t> offsets{0};  // their decoded cycles (complex vertices)
  std::vector<std::uint32_t> cycles;
  std::uint32_t components = 0, holes = 0, splits = 0, merges = 0;
  std::vector<std::string> step_labels;
};
Encoded encode(const SurfaceComplex& complex, Focus focus, TraceObserver* trace = nullptr, Numbering numbering = {},
               bool seal_holes = false);

// Trace step layouts (TraceStep::values), then pairs (boundary element, slots) for every node
// whose slot count was set in the step:
//   "Vd"        a vertex of degree d added:  [d, context]
//   "Fd", "Hd"  a face / hole coded:         [d, context, width, the width focus elements...]
//   "fd", "hd"  a boundary's last face / hole, degree implied: [d, -1, d, its elements...]
//   "S"         a split:                      [offset, range, k]
//   "M"         a merge:                      [stack position, offset, range, k]
// Boundary elements are the nodes (from = vertex, to = kNoTraceId); the gate is the focus
// while the next face is chosen and the node before the face's gap while its free vertices
// are placed; gate_from is the focus vertex of the current face. Values name elements, never
// vertices, so that renumbering a trace (TraceRecorder::replay) leaves them valid; encoder and
// decoder create the same nodes in the same order, so element ids agree between their traces.
struct StepSlots {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> slots;  // (element, slots)
  std::size_t fixed = 0;  // how many values precede the pairs
};
StepSlots step_slots(const TraceStep& step);
// Every boundary element after the first k steps of a recorded degree trace, indexed by
// element id: its vertex (in the trace's numbering), its last slot count and whether it is
// still on a boundary. What a viewer needs for Figure 4.3: slot counts on the boundary
// vertices, and the widened focus of step k (its elements, alive after k - 1 steps).
struct TraceElement {
  std::uint32_t vertex = kNoTraceId;
  std::uint32_t slots = kNoTraceId;
  bool alive = false;
};
std::vector<TraceElement> elements_after(const TraceRecorder& trace, std::size_t k);

}  // namespace ps::connectivity::degree

namespace ps::connectivity {
// The degree coder's traversal section (degree_section.cpp), as mesh_coding.cpp dispatches it.
// corners: the mesh's corner count, as the container records it (it bounds every degree).
EncodedTraversal encode_degree(RangeEncoder& encoder, const SurfaceComplex& complex, degree::Focus focus,
                               std::uint64_t corners, bool trace, TraversalNumbering numbering, std::uint8_t revision,
                               bool seal_holes = false);
DecodedTraversal decode_degree(RangeDecoder& decoder, const TraversalLimits& limits, const StreamPlace& place,
                               bool trace, std::uint8_t revision);
}  // namespace ps::connectivity
