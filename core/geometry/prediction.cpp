// The prediction plan (dissertation section 5.1, Isenburg & Alliez 2002): which rule predicts
// each position, walking the decoded faces in order. Rules and tie-breaks: geometry.h.

#include "core/geometry/prediction.h"

#include <algorithm>

namespace ps::geometry {
namespace {

// 2 cos(2 pi / n) * 65536, rounded, for n = 4 .. 64 (generated once, frozen: the bitstream
// must not depend on a platform's cos). Larger n: 2 - (2 pi / n)^2, the series' first terms.
constexpr std::int32_t kCoefficients[] = {
    0,      40503,  65536,  81722,  92682,  100407, 106039, 110265, 113512, 116058, 118092, 119740, 121095,
    122221, 123167, 123970, 124657, 125249, 125763, 126211, 126606, 126954, 127263, 127539, 127786, 128008,
    128208, 128389, 128553, 128703, 128840, 128966, 129081, 129187, 129284, 129375, 129458, 129536, 129608,
    129675, 129738, 129796, 129851, 129903, 129951, 129996, 130038, 130079, 130116, 130152, 130186, 130218,
    130248, 130276, 130304, 130329, 130354, 130377, 130400, 130421, 130441};
constexpr std::uint32_t kTableEnd = 4 + sizeof kCoefficients / sizeof kCoefficients[0];
static_assert(kTableEnd == 65);

// Per vertex, the corners that reference it in face order, each with what the rules look at
// first: its face, degree and the two neighbours in the cycle. Keeping these beside the corner
// makes the across search (the planner's innermost loop) read one array sequentially instead
// of jumping into the face offsets and cycles for every corner it looks at.
struct CornerEntry {
  std::uint32_t face = 0;
  std::uint32_t corner = 0;  // index into faces.vertices
  std::uint32_t degree = 0;  // of the face
  std::uint32_t prev = kNoVertex, next = kNoVertex;  // the cycle's neighbours of this corner
};
// An across slot's answer when the table cannot give it: scan the far vertex's corners.
constexpr std::uint32_t kScan = 0xFFFFFFFEu;

struct CornerIndex {
  std::vector<std::uint32_t> start;  // vertex -> first entry
  std::vector<CornerEntry> entries;
  // Per corner c of vertex far, two across slots: 2c for the edge to the next corner (near),
  // 2c + 1 for the edge to the previous one. Each holds the x that Planner::across_vertex(far,
  // near, c's face) would return if x is decoded (kNoVertex: no face across), or kScan where
  // more than one face across could answer (non-manifold edges), so the scan decides there.
  // A vertex numbered kScan only makes its slots scan: the answer stays the scan's.
  std::vector<std::uint32_t> across;
};

// Corners looked at around one vertex (a fan centre of a million faces would otherwise make
// every lookup next to it linear); the same on both sides, so still deterministic.
constexpr std::uint32_t kCornerLimit = 256;

// The across slots, per vertex far at once: the faces its first kCornerLimit corners offer
// for each neighbour near (in corner order, as the scan meets them), then every corner's two
// slots from those. Linear in the corners; `head` maps a neighbour to its offers while one
// vertex is filled and is cleared after it.
void fill_across(CornerIndex& index, std::uint32_t vertex_count) {
  struct Offers {
    std::uint32_t near = 0, count = 0;
    std::uint32_t face[2] = {0, 0}, x[2] = {0, 0};  // the first two, in corner order
  };
  index.across.assign(2 * index.entries.size(), kScan);
  std::vector<std::uint32_t> head(vertex_count, kNoVertex);
  std::vector<Offers> offers;
  for (std::uint32_t far = 0; far < vertex_count; ++far) {
    const std::uint32_t begin = index.start[far], end = index.start[far + 1];
    const std::uint32_t searched = std::min(end, begin + kCornerLimit);
    // What across_vertex accepts from one corner: its previous neighbour when the next one is
    // near, else its next neighbour when the previous one is near; x differs from both ends.
    const auto offer = [&](std::uint32_t near, std::uint32_t x, std::uint32_t face) {
      if (x == far || x == near) return;
      std::uint32_t& h = head[near];
      if (h == kNoVertex) {
        h = static_cast<std::uint32_t>(offers.size());
        offers.push_back({near, 0, {0, 0}, {0, 0}});
      }
      Offers& o = offers[h];
      if (o.count < 2) {
        o.face[o.count] = face;
        o.x[o.count] = x;
      }
      if (o.count < 3) ++o.count;
    };
    for (std::uint32_t e = begin; e < searched; ++e) {
      const CornerEntry& entry = index.entries[e];
      if (entry.degree < 3) continue;
      offer(entry.next, entry.prev, entry.face);
      if (entry.prev != entry.next) offer(entry.prev, entry.next, entry.face);
    }
    // A slot's answer: the one offer from another face, none, or kScan when the scan would
    // have to see which of several is decoded.
    const auto answer = [&](std::uint32_t near, std::uint32_t face) {
      if (head[near] == kNoVertex) return kNoVertex;
      const Offers& o = offers[head[near]];
      if (o.count > 2) return kScan;
      std::uint32_t x = kNoVertex;
      for (std::uint32_t k = 0; k < o.count; ++k) {
        if (o.face[k] == face) continue;
        if (x != kNoVertex) return kScan;
        x = o.x[k];
      }
      return x;
    };
    for (std::uint32_t e = begin; e < end; ++e) {
      const CornerEntry& entry = index.entries[e];
      if (entry.degree < 3) continue;  // rule_for never looks across from such a face
      index.across[2 * std::size_t(entry.corner)] = answer(entry.next, entry.face);
      index.across[2 * std::size_t(entry.corner) + 1] = answer(entry.prev, entry.face);
    }
    for (const Offers& o : offers) head[o.near] = kNoVertex;
    offers.clear();
  }
}

CornerIndex index_corners(std::uint32_t vertex_count, GeometryFaces faces) {
  CornerIndex index;
  index.start.assign(std::size_t(vertex_count) + 1, 0);
  for (const std::uint32_t v : faces.vertices) ++index.start[v + 1];
  for (std::uint32_t v = 0; v < vertex_count; ++v) index.start[v + 1] += index.start[v];
  index.entries.resize(faces.vertices.size());
  // start[v] counts up while v's entries are filled; afterwards start[v] is where v + 1's
  // entries begin, so shifting by one restores the starts without a second array.
  const std::size_t face_count = faces.offsets.empty() ? 0 : faces.offsets.size() - 1;
  for (std::uint32_t f = 0; f < face_count; ++f) {
    const std::uint32_t begin = faces.offsets[f], end = faces.offsets[f + 1], n = end - begin;
    for (std::uint32_t c = begin; c < end; ++c) {
      CornerEntry& entry = index.entries[index.start[faces.vertices[c]]++];
      entry.face = f;
      entry.corner = c;
      entry.degree = n;
      entry.prev = faces.vertices[c == begin ? end - 1 : c - 1];
      entry.next = faces.vertices[c + 1 == end ? begin : c + 1];
    }
  }
  for (std::uint32_t v = vertex_count; v > 0; --v) index.start[v] = index.start[v - 1];
  index.start[0] = 0;
  fill_across(index, vertex_count);
  return index;
}

class Planner {
 public:
  // Faces up to this degree look for their best next corner (quadratic in the degree); larger
  // ones are coded in cycle order, so a hostile face of millions of corners stays linear.
  static constexpr std::uint32_t kSearchLimit = 32;
  Planner(std::uint32_t vertex_count, GeometryFaces faces, const std::function<void(const PlannedVertex&)>& visit)
      : faces_(faces), index_(index_corners(vertex_count, faces)), decoded_(vertex_count, 0), visit_(visit) {}

  void run(std::uint32_t vertex_count) {
    const std::size_t face_count = faces_.offsets.empty() ? 0 : faces_.offsets.size() - 1;
    for (std::uint32_t f = 0; f < face_count; ++f) walk_face(f);
    for (std::uint32_t v = 0; v < vertex_count; ++v)
      if (!decoded_[v]) {
        none_for(v, plans_[0]);
        emit(plans_[0]);
      }
  }

 private:
  // Corner i + shift of the face's cycle. |shift| <= 3 here, so a few subtractions replace the
  // two divisions of a modulo (this is the planner's innermost operation).
  static std::uint32_t corner_at(std::uint32_t face_begin, std::uint32_t n, std::uint32_t i, int shift) {
    std::int64_t k = std::int64_t(i) + shift;
    while (k < 0) k += n;
    while (k >= std::int64_t(n)) k -= n;
    return face_begin + static_cast<std::uint32_t>(k);
  }
  std::uint32_t at(std::uint32_t face_begin, std::uint32_t n, std::uint32_t i, int shift) const {
    return faces_.vertices[corner_at(face_begin, n, i, shift)];
  }
  bool known(std::uint32_t v) const { return decoded_[v] != 0; }

  // The other neighbour of `far` (not `near`) in the first face other than `face` that has the
  // edge far-near and whose that corner is decoded, or kNoVertex.
  std::uint32_t across_vertex(std::uint32_t far, std::uint32_t near, std::uint32_t face) const {
    const std::uint32_t end = std::min(index_.start[far + 1], index_.start[far] + kCornerLimit);
    for (std::uint32_t e = index_.start[far]; e < end; ++e) {
      const CornerEntry& entry = index_.entries[e];
      if (entry.face == face || entry.degree < 3) continue;
      std::uint32_t x = kNoVertex;
      if (entry.next == near) x = entry.prev;
      else if (entry.prev == near) x = entry.next;
      if (x != kNoVertex && x != far && x != near && known(x)) return x;
    }
    return kNoVertex;
  }

  // Every face around v (the connectivity is known): within candidates from faces with three
  // decoded consecutive corners next to v, else across candidates from decoded edges one step
  // away from v with a decoded face on their other side. Fills `out` in place (the walk keeps
  // two plans and swaps which is the best, instead of copying 72 bytes per look); candidates
  // past out.count keep whatever they held, and nobody reads them.
  void rule_for(std::uint32_t begin, std::uint32_t n, std::uint32_t i, PlannedVertex& out) {
    const std::uint32_t v = faces_.vertices[begin + i];
    out.vertex = v;
    out.rule = Rule::within;
    out.count = 0;  // the within candidates go straight into out, the across ones aside
    std::uint8_t across = 0;
    const auto add = [](Candidate* list, std::uint8_t& count, Candidate c) {
      if (count < kMaxCandidates) list[count++] = c;
    };
    const std::uint32_t end = std::min(index_.start[v + 1], index_.start[v] + kCornerLimit);
    for (std::uint32_t e = index_.start[v]; e < end && out.count < kMaxCandidates; ++e) {
      const CornerEntry& entry = index_.entries[e];
      const std::uint32_t g = entry.face, g_n = entry.degree;
      if (g_n < 3) continue;  // no rule uses a face of fewer than three corners
      const std::uint32_t g_begin = faces_.offsets[g], j = entry.corner - g_begin;
      // An across candidate from the edge near-far, near next to v; `slot` is far's across
      // slot for that edge (see CornerIndex::across).
      const auto try_across = [&](std::uint32_t near, std::uint32_t far, std::size_t slot) {
        if (!known(near) || !known(far) || near == far || near == v || far == v) return;
        std::uint32_t x = index_.across[slot];
        if (x == kScan) x = across_vertex(far, near, g);
        else if (x != kNoVertex && !known(x)) x = kNoVertex;
        if (x != kNoVertex) add(across_, across, {far, x, near, 0});
      };
      if (g_n == 3) {
        // No within rule in a triangle, and its two sides name the same edge: the one from
        // the previous corner (near) to the next (far), which is far's edge to its next.
        if (!out.count && across < kMaxCandidates)
          try_across(entry.prev, entry.next, 2 * std::size_t(corner_at(g_begin, 3, j, 1)));
        continue;
      }
      for (const int side : {-1, 1}) {
        const std::uint32_t p1 = at(g_begin, g_n, j, side), p2 = at(g_begin, g_n, j, 2 * side),
                            p3 = at(g_begin, g_n, j, 3 * side);
        if (known(p1) && known(p2) && known(p3) && p1 != v && p2 != v && p3 != v)
          add(out.candidates, out.count, {p1, p2, p3, polygon_coefficient(g_n)});
        if (g_n == 4) break;  // a quad's two sides give the same parallelogram
      }
      if (out.count || across == kMaxCandidates) continue;
      // Far two corners back (near is its next) or two ahead (near is its previous).
      const std::uint32_t back = corner_at(g_begin, g_n, j, -2), ahead = corner_at(g_begin, g_n, j, 2);
      try_across(entry.prev, faces_.vertices[back], 2 * std::size_t(back));
      try_across(entry.next, faces_.vertices[ahead], 2 * std::size_t(ahead) + 1);
    }
    if (out.count) return;
    if (across) {
      out.rule = Rule::across;
      out.count = across;
      std::copy(across_, across_ + across, out.candidates);
      return;
    }
    out.rule = Rule::delta;
    out.count = 1;
    for (const int side : {-1, 1}) {
      const std::uint32_t near = at(begin, n, i, side);
      if (known(near)) {
        out.candidates[0] = {near, kNoVertex, kNoVertex, 0};
        return;
      }
    }
    for (std::uint32_t k = 0; k < n; ++k) {
      if (known(faces_.vertices[begin + k])) {
        out.candidates[0] = {faces_.vertices[begin + k], kNoVertex, kNoVertex, 0};
        return;
      }
    }
    none_for(v, out);
  }

  void none_for(std::uint32_t v, PlannedVertex& out) const {
    out.vertex = v;
    out.rule = Rule::none;
    out.count = 0;
    if (last_ != kNoVertex) {
      out.count = 1;
      out.candidates[0] = {last_, kNoVertex, kNoVertex, 0};
    }
  }

  void emit(const PlannedVertex& p) {
    decoded_[p.vertex] = 1;
    last_ = p.vertex;
    visit_(p);
  }

  void walk_face(std::uint32_t face) {
    const std::uint32_t begin = faces_.offsets[face], n = faces_.offsets[face + 1] - begin;
    if (n > kSearchLimit) {
      // Large faces in cycle order from the first undecoded corner after a decoded one: linear,
      // and the runs of decoded corners that WITHIN needs grow as it goes.
      std::uint32_t start = 0;
      for (std::uint32_t i = 0; i < n; ++i)
        if (!known(faces_.vertices[begin + i]) && known(at(begin, n, i, -1))) {
          start = i;
          break;
        }
      for (std::uint32_t t = 0; t < n; ++t) {
        const std::uint32_t i = (start + t) % n;
        if (known(faces_.vertices[begin + i])) continue;
        rule_for(begin, n, i, plans_[0]);
        emit(plans_[0]);
      }
      return;
    }
    std::uint32_t last = 0;
    for (;;) {
      int best = 0;  // plans_[best] is the best so far, plans_[1 - best] the one looked at
      std::uint32_t best_i = n;
      for (std::uint32_t t = 0; t < n; ++t) {
        // (last + t) mod n without a division: both are below n.
        const std::uint32_t i = last + t < n ? last + t : last + t - n;
        if (known(faces_.vertices[begin + i])) continue;
        PlannedVertex& candidate = plans_[1 - best];
        rule_for(begin, n, i, candidate);
        if (best_i == n || candidate.rule < plans_[best].rule ||
            (candidate.rule == plans_[best].rule && candidate.count > plans_[best].count)) {
          best = 1 - best;
          best_i = i;
          if (candidate.rule == Rule::within) break;
        }
      }
      if (best_i == n) return;
      emit(plans_[best]);
      last = best_i;
    }
  }

  GeometryFaces faces_;
  CornerIndex index_;
  std::vector<std::uint8_t> decoded_;
  const std::function<void(const PlannedVertex&)>& visit_;
  std::uint32_t last_ = kNoVertex;  // the position planned last
  PlannedVertex plans_[2];          // walk_face's scratch (see rule_for)
  Candidate across_[kMaxCandidates];  // rule_for's across candidates while it looks for within ones
};

}  // namespace

std::int32_t polygon_coefficient(std::uint32_t degree) {
  if (degree < 4) return 0;
  if (degree < kTableEnd) return kCoefficients[degree - 4];
  // 2 - (2 pi / n)^2 in 16.16: 4 pi^2 * 65536 = 2587247 (rounded).
  return 131072 - static_cast<std::int32_t>(2587247ull / (std::uint64_t(degree) * degree));
}

std::vector<PlannedVertex> plan_prediction(std::uint32_t vertex_count, GeometryFaces faces) {
  std::vector<PlannedVertex> plan;
  plan.reserve(vertex_count);
  plan_prediction(vertex_count, faces, [&](const PlannedVertex& p) { plan.push_back(p); });
  return plan;
}

void plan_prediction(std::uint32_t vertex_count, GeometryFaces faces,
                     const std::function<void(const PlannedVertex&)>& visit) {
  Planner(vertex_count, faces, visit).run(vertex_count);
}

}  // namespace ps::geometry
