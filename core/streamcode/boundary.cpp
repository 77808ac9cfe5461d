// The streaming coder's boundary (chapters-5-9 brief section 4.1; the update of section 4.2,
// steps 4 and 5): matching face edges against open half-edges, and finalization.

#include "core/streamcode/boundary.h"

#include <algorithm>

namespace ps::streamcode {
namespace {

// Removes one occurrence of `value` by moving the last element into its place (the same order
// of operations on both sides keeps the lists identical).
void remove_from(std::vector<std::uint32_t>& list, std::uint32_t value) {
  const auto at = std::find(list.begin(), list.end(), value);
  *at = list.back();
  list.pop_back();
}

}  // namespace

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
  v.active_at = active_.add(slot, [this](std::uint32_t moved, std::uint32_t at) { vertices_[moved].active_at = at; });
  peak_ = std::max(peak_, active_count());
  return slot;
}

std::uint32_t Boundary::find_edge(std::uint32_t from, std::uint32_t to) const {
  for (const std::uint32_t id : vertices_[to].incoming)
    if (edges_[id].from == from) return id;
  return kNone;
}

std::uint32_t Boundary::new_edge(std::uint32_t from, std::uint32_t to, const Grid& across) {
  std::uint32_t id;
  if (free_edges_.empty()) {
    id = static_cast<std::uint32_t>(edges_.size());
    edges_.emplace_back();
  } else {
    id = free_edges_.back();
    free_edges_.pop_back();
  }
  edges_[id] = HalfEdge{from, to, across};
  vertices_[from].outgoing.push_back(id);
  vertices_[to].incoming.push_back(id);
  return id;
}

void Boundary::free_edge(std::uint32_t id) {
  const HalfEdge& e = edges_[id];
  remove_from(vertices_[e.from].outgoing, id);
  remove_from(vertices_[e.to].incoming, id);
  free_edges_.push_back(id);
}

void Boundary::add_face(std::span<const std::uint32_t> corners) {
  const std::size_t n = corners.size();
  matched_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t a = corners[i], b = corners[(i + 1) % n];
    const std::uint32_t id = find_edge(b, a);
    if (id != kNone) {
      free_edge(id);
      matched_[i] = 1;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (matched_[i]) continue;
    const std::uint32_t a = corners[i], b = corners[(i + 1) % n];
    new_edge(a, b, vertices_[corners[(i + n - 1) % n]].position);
  }
  for (std::size_t i = 0; i < n; ++i) ++vertices_[corners[i]].uses;
  // Move to front (version 3): the face's corners become the newest entries of the active
  // order, c0 the newest, so an index codes how long ago a vertex was last used.
  for (std::size_t i = n; move_to_front && i-- > 0;) {
    Vertex& v = vertices_[corners[i]];
    if (v.active_at + 1 == active_.end_position()) continue;
    active_.remove(v.active_at);
    v.active_at = active_.add(corners[i], [this](std::uint32_t moved, std::uint32_t at) { vertices_[moved].active_at = at; });
  }
  // Move to front, last corner first so that c0 ends in slot 0.
  for (std::size_t i = n; i-- > 0;) {
    const std::uint32_t v = corners[i];
    int at = kCacheSlots - 1;
    for (int s = 0; s < kCacheSlots; ++s)
      if (cache_[s] == v) {
        at = s;
        break;
      }
    for (int s = at; s > 0; --s) cache_[s] = cache_[s - 1];
    cache_[0] = v;
  }
}

void Boundary::finalize(std::uint32_t slot) {
  Vertex& v = vertices_[slot];
  while (!v.incoming.empty()) free_edge(v.incoming.back());
  while (!v.outgoing.empty()) free_edge(v.outgoing.back());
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
