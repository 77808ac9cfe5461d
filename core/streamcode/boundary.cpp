// The streaming coder's boundary (chapters-5-9 brief section 4.1; the update of section 4.2,
// steps 4 and 5): matching face edges against open half-edges, and finalization.

#include "core/streamcode/boundary.h"

#include <algorithm>
#include <utility>

namespace ps::streamcode {

std::uint32_t Boundary::add_vertex(const Grid& position, std::uint64_t output) {
  std::uint32_t slot;
  if (free_vertices_.empty()) {
    slot = static_cast<std::uint32_t>(vertices_.size());
    vertices_.emplace_back();
  } else {
    slot = free_vertices_.back();
    free_vertices_.pop_back();
  }
  Vertex& v = vertices_[slot];
  v.position = position;
  v.uses = 0;
  v.output = output;
  v.face_mark = 0;
  v.active_at = active_.add(slot, [this](std::uint32_t moved, std::uint32_t at) { vertices_[moved].active_at = at; });
  peak_ = std::max(peak_, active_count());
  return slot;
}

std::uint32_t Boundary::find_indexed(std::uint32_t from, std::uint32_t to) const {
  const auto at = long_lists_.lower_bound(Incoming{to, from, 0});
  return at != long_lists_.end() && at->to == to && at->from == from ? vertices_[to].incoming[at->at] : kNone;
}

// A list that outgrows kShortList gets its index (and keeps it until its vertex is finalized).
void Boundary::index_incoming(std::uint32_t slot) {
  Vertex& v = vertices_[slot];
  v.indexed = true;
  for (std::uint32_t at = 0; at < v.incoming.size(); ++at) long_lists_.insert(Incoming{slot, edges_[v.incoming[at]].from, at});
}

void Boundary::push_incoming(std::uint32_t id) {
  HalfEdge& e = edges_[id];
  Vertex& v = vertices_[e.to];
  e.at_to = static_cast<std::uint32_t>(v.incoming.size());
  v.incoming.push_back(id);
  if (v.indexed) [[unlikely]] long_lists_.insert(Incoming{e.to, e.from, e.at_to});
  else if (v.incoming.size() > kShortList) [[unlikely]] index_incoming(e.to);
}

std::uint32_t Boundary::new_edge(std::uint32_t from, std::uint32_t to, std::uint32_t before) {
  std::uint32_t id;
  if (free_edges_.empty()) {
    id = static_cast<std::uint32_t>(edges_.size());
    edges_.emplace_back();
  } else {
    id = free_edges_.back();
    free_edges_.pop_back();
  }
  HalfEdge& e = edges_[id];
  e.from = from;
  e.to = to;
  const Vertex& across = vertices_[before];
  e.across = across.position;
  if (block_geometry) {
    e.block = block;
    e.across_local = across.block == block ? across.block_local : kNone;
    created_.push_back(id);
  }
  EdgeList& out = vertices_[from].outgoing;
  e.at_from = static_cast<std::uint32_t>(out.size());
  out.push_back(id);
  push_incoming(id);
  return id;
}

// The index follows free_edge: `id` leaves its place in its incoming list, `last` moves there.
void Boundary::unindex(std::uint32_t id, std::uint32_t last) {
  const HalfEdge& e = edges_[id];
  long_lists_.erase(Incoming{e.to, e.from, e.at_to});
  if (last == id) return;
  long_lists_.erase(Incoming{e.to, edges_[last].from, static_cast<std::uint32_t>(vertices_[e.to].incoming.size() - 1)});
  long_lists_.insert(Incoming{e.to, edges_[last].from, e.at_to});
}

// Each list loses the edge by moving its last element into its place (the same order of
// operations on both sides keeps the lists identical).
void Boundary::free_edge(std::uint32_t id) {
  const HalfEdge& e = edges_[id];
  EdgeList& out = vertices_[e.from].outgoing;
  if (e.at_from + 1 != out.size()) {
    out[e.at_from] = out.back();
    edges_[out.back()].at_from = e.at_from;
  }
  out.pop_back();
  Vertex& to = vertices_[e.to];
  EdgeList& in = to.incoming;
  const std::uint32_t last = in.back();
  if (to.indexed) [[unlikely]]
    unindex(id, last);
  if (last != id) {
    in[e.at_to] = last;
    edges_[last].at_to = e.at_to;
  }
  in.pop_back();
  free_edges_.push_back(id);
}

void Boundary::add_face(std::span<const std::uint32_t> corners) {
  const std::size_t n = corners.size();
  matched_.resize(n);
  matches_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t a = corners[i], b = corners[i + 1 < n ? i + 1 : 0];
    const std::uint32_t id = find_edge(b, a);
    matched_[i] = id != kNone;
    if (id == kNone) continue;
    if (block_geometry) matches_.push_back({b, a, edges_[id].across, edges_[id].block});
    free_edge(id);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (matched_[i]) continue;
    const std::uint32_t a = corners[i], b = corners[i + 1 < n ? i + 1 : 0];
    new_edge(a, b, corners[i > 0 ? i - 1 : n - 1]);
  }
  ++faces_;
  distinct_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    Vertex& v = vertices_[corners[i]];
    ++v.uses;
    if (v.face_mark != faces_) {
      v.face_mark = faces_;
      distinct_.push_back(corners[i]);
    }
  }
  // Move to front (versions 3 and 4): the face's corners become the newest entries of the active
  // order, c0 the newest, so an index codes how long ago a vertex was last used.
  for (std::size_t i = n; move_to_front && i-- > 0;) {
    Vertex& v = vertices_[corners[i]];
    if (v.active_at + 1 == active_.end_position()) continue;
    active_.remove(v.active_at);
    v.active_at = active_.add(corners[i], [this](std::uint32_t moved, std::uint32_t at) { vertices_[moved].active_at = at; });
  }
  // Move to front, last corner first so that c0 ends in slot 0 (the corners are usually near
  // the front already, so the pass below is short).
  // One pass: each slot takes the entry before it until the vertex itself comes out (or the
  // last entry falls off), so the search and the shift stop together.
  for (std::size_t i = n; i-- > 0;) {
    const std::uint32_t v = corners[i];
    std::uint32_t carried = v;
    for (int s = 0; s < kCacheSlots; ++s) {
      std::swap(carried, cache_[s]);
      if (carried == v) break;
    }
  }
}

void Boundary::finalize(std::uint32_t slot) {
  Vertex& v = vertices_[slot];
  while (!v.incoming.empty()) free_edge(v.incoming.back());
  while (!v.outgoing.empty()) free_edge(v.outgoing.back());
  v.indexed = false;  // its index entries left with its incoming edges
  active_.remove(v.active_at);
  v.active_at = kNone;
  for (int s = 0; s < kCacheSlots; ++s)
    if (cache_[s] == slot) {
      for (int t = s; t + 1 < kCacheSlots; ++t) cache_[t] = cache_[t + 1];
      cache_[kCacheSlots - 1] = kNone;
      break;
    }
  free_vertices_.push_back(slot);
}

}  // namespace ps::streamcode
