#pragma once
// The coder state both sides of the streaming coder keep (chapters-5-9 brief section 4.1, and
// the update of 4.2 steps 4-5): active vertices with their grid positions, use counts and
// open boundary half-edges, the indexable active set and a cache of the most recently used
// vertices (SMC's holds the previous triangle's three; 16 here, most recent first). Encoder and decoder make the same calls in the same order, so every index and
// candidate list is the same on both sides. Memory follows the number of active vertices and
// open half-edges: records are pooled and reused, nothing is kept for finalized vertices.

#include <array>
#include <cstdint>
#include <set>
#include <span>
#include <vector>

#include <boost/container/small_vector.hpp>

#include "core/streamcode/active_set.h"

namespace ps::streamcode {

inline constexpr std::uint32_t kNone = 0xFFFFFFFFu;
inline constexpr int kCacheSlots = 16;
inline constexpr std::uint64_t kNoBlock = ~0ull;
using Grid = std::array<std::int32_t, 3>;

struct HalfEdge {
  std::uint32_t from = kNone, to = kNone;
  // Where the edge sits in `from`'s outgoing and `to`'s incoming list, so that removing it
  // costs no search (a vertex of a non-manifold fan may hold thousands).
  std::uint32_t at_from = kNone, at_to = kNone;
  Grid across{};  // the vertex before `from` in the face that made the edge
  // Format 6, mode 1 (Boundary::block_geometry): the block whose face made the edge and, when
  // `across` is a vertex new in that block (its position known only at the block's end), its
  // local id there (BlockGeometry), else kNone.
  std::uint64_t block = kNoBlock;
  std::uint32_t across_local = kNone;
};

// A vertex's open half-edges in one direction. Most active vertices hold one or two, so a few
// are kept in place and only high-valence or non-manifold vertices spill to the heap: no
// allocation and no pointer chase per face on an ordinary surface.
using EdgeList = boost::container::small_vector<std::uint32_t, 4>;

struct Vertex {
  Grid position{};
  std::uint32_t uses = 0;
  std::uint32_t active_at = kNone;  // position in the active set's order
  std::uint64_t output = 0;         // index in the decoded stream
  std::uint64_t face_mark = 0;      // the last face (add_face's count) that listed it as distinct
  bool indexed = false;             // its incoming edges are in Boundary::long_lists_
  // Format 6, mode 1: the block in which this vertex last got a local id there, and that id.
  std::uint64_t block = kNoBlock;
  std::uint32_t block_local = kNone;
  EdgeList incoming, outgoing;  // open half-edges ending / starting here
};

class Boundary {
 public:
  // A new active vertex (a pooled record); returns its slot.
  std::uint32_t add_vertex(const Grid& position, std::uint64_t output);
  Vertex& vertex(std::uint32_t slot) { return vertices_[slot]; }
  const HalfEdge& edge(std::uint32_t id) const { return edges_[id]; }

  std::uint32_t active_count() const { return active_.size(); }
  // Versions 3 and 4 (the default): add_face moves its corners to the newest end of the active order,
  // so active indices rank vertices by their last use; version 2 kept the activation order.
  bool move_to_front = true;
  // Active index: the rank of the vertex in the active order (activation or last use), and back.
  std::uint32_t active_index(std::uint32_t slot) const { return active_.rank(vertices_[slot].active_at); }
  std::uint32_t active_vertex(std::uint32_t index) const { return active_.at_rank(index); }
  std::uint32_t peak_active() const { return peak_; }

  // Format 6, mode 1 (positions coded at the end of each block, core/streamcode/block_geometry.h):
  // new half-edges remember the current block and their across vertex's local id, and add_face
  // reports the open half-edges its edges matched (matches(); the ones made in earlier blocks
  // stand for faces whose positions are known) and created_edges() lists the half-edges made
  // in the current block, for the decoder to fill in their across positions at its end.
  bool block_geometry = false;
  std::uint64_t block = 0;
  struct Match {
    std::uint32_t from, to;  // the matched open half-edge from -> to (the face has to -> from)
    Grid across;
    std::uint64_t block;
  };
  const std::vector<Match>& matches() const { return matches_; }
  std::vector<std::uint32_t>& created_edges() { return created_; }
  HalfEdge& edge(std::uint32_t id) { return edges_[id]; }

  // The open half-edge from -> to ending at `to`, or kNone (the first one in `to`'s list).
  // Constant time for a short list, logarithmic for a long one (an index by origin), so that
  // a fan of duplicated faces (kept, not an error) costs no scan per face.
  std::uint32_t find_edge(std::uint32_t from, std::uint32_t to) const {
    const Vertex& v = vertices_[to];
    if (v.indexed) [[unlikely]]
      return find_indexed(from, to);
    for (const std::uint32_t id : v.incoming)
      if (edges_[id].from == from) return id;
    return kNone;
  }

  // The face (slots, in coded order) joins the mesh: each edge a -> b that runs against an
  // open half-edge b -> a closes it, every other edge becomes an open half-edge. All matches
  // are found (and removed) before the new half-edges are added. Use counts grow; the face's
  // corners move to the front of the cache (most recently used first, c0 first).
  // distinct() lists the face's corners once each, in cycle order (the finalization flags'
  // order), found by a mark per vertex: no search, whatever the degree.
  void add_face(std::span<const std::uint32_t> corners);
  const std::vector<std::uint32_t>& distinct() const { return distinct_; }
  // Removes the vertex from the active set and frees its open half-edges.
  void finalize(std::uint32_t slot);

  // Cache slot s holds a vertex slot or kNone: the most recently used active vertices, newest
  // first, each once.
  const std::array<std::uint32_t, kCacheSlots>& cache() const { return cache_; }
  int cache_slot_of(std::uint32_t slot) const {
    for (int s = 0; s < kCacheSlots; ++s)
      if (cache_[s] == slot) return s;
    return -1;
  }
  // Open half-edges at a vertex, both directions.
  std::uint32_t open_edges(std::uint32_t slot) const {
    return static_cast<std::uint32_t>(vertices_[slot].incoming.size() + vertices_[slot].outgoing.size());
  }

 private:
  // `before` is the vertex before `from` in the face (the edge's across vertex).
  std::uint32_t new_edge(std::uint32_t from, std::uint32_t to, std::uint32_t before);
  void free_edge(std::uint32_t id);

  std::vector<Vertex> vertices_;
  std::vector<std::uint32_t> free_vertices_;
  std::vector<HalfEdge> edges_;
  std::vector<std::uint32_t> free_edges_;
  ActiveSet active_;
  std::array<std::uint32_t, kCacheSlots> cache_ = empty_cache();
  static std::array<std::uint32_t, kCacheSlots> empty_cache() {
    std::array<std::uint32_t, kCacheSlots> c;
    c.fill(kNone);
    return c;
  }
  void push_incoming(std::uint32_t id);
  std::uint32_t find_indexed(std::uint32_t from, std::uint32_t to) const;
  void unindex(std::uint32_t id, std::uint32_t last);
  void index_incoming(std::uint32_t slot);

  std::vector<std::uint8_t> matched_;  // scratch for add_face
  std::vector<Match> matches_;
  std::vector<std::uint32_t> created_;
  std::vector<std::uint32_t> distinct_;
  std::uint64_t faces_ = 0;
  std::uint32_t peak_ = 0;
  // Vertices whose incoming list grew beyond kShortList: (to, from, position in to's list) for
  // each of their incoming edges, so find_edge takes the first by a lower bound.
  static constexpr std::size_t kShortList = 16;
  struct Incoming {
    std::uint32_t to, from, at;
    bool operator<(const Incoming& o) const {
      return to != o.to ? to < o.to : from != o.from ? from < o.from : at < o.at;
    }
  };
  std::set<Incoming> long_lists_;
};

}  // namespace ps::streamcode
