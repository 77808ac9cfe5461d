#pragma once
// The prediction plan (internal header; the rules are documented in geometry.h): from the
// decoded faces alone, the order in which positions are coded and, per position, its rule and
// the already coded positions its prediction uses. Encoder and decoder build the same plan,
// so the decoder knows every reference before it decodes a corrector.

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "core/geometry/geometry.h"

namespace ps::geometry {

// NEAR (geometry revision 2) is never planned: the coder may code a free position with it.
enum class Rule : std::uint8_t { within = 0, across = 1, delta = 2, none = 3, near = 4 };
inline constexpr int kRuleCount = 5;

inline constexpr std::uint32_t kNoVertex = 0xFFFFFFFFu;

// One prediction p1 + c (p1 - p2) - (p2 - p3), c = coefficient / 65536: a polygonal
// parallelogram within a face (c = c_n), or across an edge with c = 0 (p1 = far, p2 = x, p3 =
// near: far + near - x). DELTA and NONE use p1 alone.
struct Candidate {
  std::uint32_t p1 = kNoVertex, p2 = kNoVertex, p3 = kNoVertex;
  std::int32_t coefficient = 0;
};
inline constexpr int kMaxCandidates = 4;

// One coded position: its rule and the predictions averaged for it (none: count 0 for the
// very first position). Only the first `count` candidates mean anything.
struct PlannedVertex {
  std::uint32_t vertex = 0;
  Rule rule = Rule::none;
  bool in_no_face = false;  // a free position (NONE, planned after every face; revision 2: NEAR)
  std::uint8_t count = 0;
  Candidate candidates[kMaxCandidates];
};

// Per vertex, the corners that reference it in face order, each with what the rules look at
// first: its face, degree and the two neighbours in the cycle. Keeping these beside the corner
// makes the across search (the planner's innermost loop) read one array sequentially instead
// of jumping into the face offsets and cycles for every corner it looks at. The coder reuses
// it for the faces around a NEAR reference.
struct CornerEntry {
  std::uint32_t face = 0;
  std::uint32_t corner = 0;  // index into faces.vertices
  std::uint32_t degree = 0;  // of the face
  std::uint32_t prev = kNoVertex, next = kNoVertex;  // the cycle's neighbours of this corner
};
struct CornerIndex {
  std::vector<std::uint32_t> start;  // vertex -> first entry (vertex_count + 1 of them)
  std::vector<CornerEntry> entries;
};
CornerIndex index_corners(std::uint32_t vertex_count, GeometryFaces faces);

// Every position exactly once: those the faces reference in walking order, then the rest in
// index order.
std::vector<PlannedVertex> plan_prediction(std::uint32_t vertex_count, GeometryFaces faces);
// The same plan handed to `visit` one position at a time, as it is made: the decoder codes
// each position right away instead of first storing a plan of 72 bytes per position.
void plan_prediction(std::uint32_t vertex_count, GeometryFaces faces,
                     const std::function<void(const PlannedVertex&)>& visit);
// The same over a corner index the caller made of `faces` (and keeps for itself).
std::vector<PlannedVertex> plan_prediction(const CornerIndex& index, GeometryFaces faces);
void plan_prediction(const CornerIndex& index, GeometryFaces faces, const std::function<void(const PlannedVertex&)>& visit);
// The plan of the positions not `known` yet (known[v] != 0: coded before, a known reference
// and never planned), `last` the position coded last (NONE's reference; kNoVertex: none). The
// streaming coder (format 6) plans each block's new positions this way, over the block's faces
// and the earlier faces next to them.
void plan_prediction(const CornerIndex& index, GeometryFaces faces, std::span<const std::uint8_t> known,
                     std::uint32_t last, const std::function<void(const PlannedVertex&)>& visit);

// c_n = 2 cos(2 pi / n) in 16-bit fixed point (n >= 4).
std::int32_t polygon_coefficient(std::uint32_t degree);

}  // namespace ps::geometry
