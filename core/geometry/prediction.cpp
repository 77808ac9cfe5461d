// The prediction plan (dissertation section 5.1, Isenburg & Alliez 2002): which rule predicts
// each position, walking the decoded faces in order. Rules and tie-breaks: geometry.h.

#include "core/geometry/prediction.h"

#include <algorithm>
#include <stdexcept>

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

class Planner {
 public:
  // Faces up to this degree look for their best next corner (quadratic in the degree); larger
  // ones are coded in cycle order, so a hostile face of millions of corners stays linear.
  static constexpr std::uint32_t kSearchLimit = 32;
  // Corners looked at around one vertex (a fan centre of a million faces would otherwise make
  // every lookup next to it linear); the same on both sides, so still deterministic.
  static constexpr std::uint32_t kCornerLimit = 256;

  Planner(const CornerIndex& index, GeometryFaces faces, const std::function<void(const PlannedVertex&)>& visit)
      : faces_(faces), index_(index), decoded_(index.start.size() - 1, 0), visit_(visit) {}
  // Positions already known (never planned) and the one coded last.
  Planner(const CornerIndex& index, GeometryFaces faces, std::span<const std::uint8_t> known, std::uint32_t last,
          const std::function<void(const PlannedVertex&)>& visit)
      : faces_(faces), index_(index), decoded_(known.begin(), known.end()), visit_(visit), last_(last) {}

  void run(std::uint32_t vertex_count) {
    const std::size_t face_count = faces_.offsets.empty() ? 0 : faces_.offsets.size() - 1;
    for (std::uint32_t f = 0; f < face_count; ++f) walk_face(f);
    for (std::uint32_t v = 0; v < vertex_count; ++v)
      if (!decoded_[v]) {
        none_for(v, plans_[0]);
        plans_[0].in_no_face = true;
        emit(plans_[0]);
      }
  }

 private:
  // Corner i + shift of the face's cycle. |shift| <= 3 here, so a few subtractions replace the
  // two divisions of a modulo (this is the planner's innermost operation).
  std::uint32_t at(std::uint32_t face_begin, std::uint32_t n, std::uint32_t i, int shift) const {
    std::int64_t k = std::int64_t(i) + shift;
    while (k < 0) k += n;
    while (k >= std::int64_t(n)) k -= n;
    return faces_.vertices[face_begin + static_cast<std::uint32_t>(k)];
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
    out.in_no_face = false;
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
      // An across candidate from the edge near-far, near next to v on the given side.
      const auto try_across = [&](std::uint32_t near, std::uint32_t far) {
        if (!known(near) || !known(far) || near == far || near == v || far == v) return;
        const std::uint32_t x = across_vertex(far, near, g);
        if (x != kNoVertex) add(across_, across, {far, x, near, 0});
      };
      if (g_n == 3) {
        // No within rule in a triangle, and its two sides name the same edge: the one from
        // the previous corner (near) to the next (far).
        if (!out.count && across < kMaxCandidates) try_across(entry.prev, entry.next);
        continue;
      }
      const std::uint32_t g_begin = faces_.offsets[g], j = entry.corner - g_begin;
      for (const int side : {-1, 1}) {
        const std::uint32_t p1 = at(g_begin, g_n, j, side), p2 = at(g_begin, g_n, j, 2 * side),
                            p3 = at(g_begin, g_n, j, 3 * side);
        if (known(p1) && known(p2) && known(p3) && p1 != v && p2 != v && p3 != v)
          add(out.candidates, out.count, {p1, p2, p3, polygon_coefficient(g_n)});
        if (g_n == 4) break;  // a quad's two sides give the same parallelogram
      }
      if (out.count || across == kMaxCandidates) continue;
      try_across(entry.prev, at(g_begin, g_n, j, -2));
      try_across(entry.next, at(g_begin, g_n, j, 2));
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
    out.in_no_face = false;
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
  const CornerIndex& index_;
  std::vector<std::uint8_t> decoded_;
  const std::function<void(const PlannedVertex&)>& visit_;
  std::uint32_t last_ = kNoVertex;  // the position planned last
  PlannedVertex plans_[2];          // walk_face's scratch (see rule_for)
  Candidate across_[kMaxCandidates];  // rule_for's across candidates while it looks for within ones
};

}  // namespace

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
  return index;
}

std::int32_t polygon_coefficient(std::uint32_t degree) {
  if (degree < 4) return 0;
  if (degree < kTableEnd) return kCoefficients[degree - 4];
  // 2 - (2 pi / n)^2 in 16.16: 4 pi^2 * 65536 = 2587247 (rounded).
  return 131072 - static_cast<std::int32_t>(2587247ull / (std::uint64_t(degree) * degree));
}

std::vector<PlannedVertex> plan_prediction(std::uint32_t vertex_count, GeometryFaces faces) {
  return plan_prediction(index_corners(vertex_count, faces), faces);
}

void plan_prediction(std::uint32_t vertex_count, GeometryFaces faces,
                     const std::function<void(const PlannedVertex&)>& visit) {
  plan_prediction(index_corners(vertex_count, faces), faces, visit);
}

std::vector<PlannedVertex> plan_prediction(const CornerIndex& index, GeometryFaces faces) {
  std::vector<PlannedVertex> plan;
  plan.reserve(index.start.size() - 1);
  plan_prediction(index, faces, [&](const PlannedVertex& p) { plan.push_back(p); });
  return plan;
}

void plan_prediction(const CornerIndex& index, GeometryFaces faces, const std::function<void(const PlannedVertex&)>& visit) {
  const std::uint32_t vertex_count = static_cast<std::uint32_t>(index.start.size() - 1);
  Planner(index, faces, visit).run(vertex_count);
}

void plan_prediction(const CornerIndex& index, GeometryFaces faces, std::span<const std::uint8_t> known,
                     std::uint32_t last, const std::function<void(const PlannedVertex&)>& visit) {
  const std::uint32_t vertex_count = static_cast<std::uint32_t>(index.start.size() - 1);
  if (known.size() != vertex_count) throw std::logic_error("plan_prediction: one known flag per position");
  Planner(index, faces, known, last, visit).run(vertex_count);
}

}  // namespace ps::geometry
