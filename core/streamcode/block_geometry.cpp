// Format version 6's per-block positions (block_geometry.h).

#include "core/streamcode/block_geometry.h"

#include "core/geometry/prediction.h"

namespace ps::streamcode {

void BlockGeometry::begin(const Grid& last) {
  q_.clear();
  known_.clear();
  slot_of_.clear();
  local_of_new_.clear();
  offsets_.assign(1, 0);
  vertices_.clear();
  boundary_.created_edges().clear();
  last_local_ = add_known(last);
}

std::uint32_t BlockGeometry::add_known(const Grid& g) {
  const std::uint32_t id = static_cast<std::uint32_t>(q_.size());
  q_.push_back({static_cast<std::uint32_t>(g[0]), static_cast<std::uint32_t>(g[1]), static_cast<std::uint32_t>(g[2])});
  known_.push_back(1);
  slot_of_.push_back(kNone);
  return id;
}

void BlockGeometry::add_new(std::uint32_t slot, const Grid& g) {
  const std::uint32_t id = add_known(g);
  known_[id] = 0;
  slot_of_[id] = slot;
  local_of_new_.push_back(id);
  if (slot == kNone) return;  // a vertex no face uses
  Vertex& v = boundary_.vertex(slot);
  v.block = boundary_.block;
  v.block_local = id;
}

std::uint32_t BlockGeometry::local(std::uint32_t slot) {
  Vertex& v = boundary_.vertex(slot);
  if (v.block != boundary_.block) {
    v.block = boundary_.block;
    v.block_local = add_known(v.position);
  }
  return v.block_local;
}

void BlockGeometry::add_local_face(std::span<const std::uint32_t> locals) {
  vertices_.insert(vertices_.end(), locals.begin(), locals.end());
  offsets_.push_back(static_cast<std::uint32_t>(vertices_.size()));
}

void BlockGeometry::add_face(std::span<const std::uint32_t> slots) {
  // The earlier faces across the edges this face closed: their triangles (across, from, to).
  for (const Boundary::Match& match : boundary_.matches()) {
    if (match.block == boundary_.block) continue;  // made in this block: that face is here
    const std::array<std::uint32_t, 3> ghost{add_known(match.across), local(match.from), local(match.to)};
    add_local_face(ghost);
  }
  for (const std::uint32_t slot : slots) vertices_.push_back(local(slot));
  offsets_.push_back(static_cast<std::uint32_t>(vertices_.size()));
}

void BlockGeometry::plan(const std::function<void(const geometry::PlannedVertex&)>& visit) {
  const GeometryFaces faces{offsets_, vertices_};
  const geometry::CornerIndex corners = geometry::index_corners(static_cast<std::uint32_t>(q_.size()), faces);
  geometry::plan_prediction(corners, faces, known_, last_local_, [&](const geometry::PlannedVertex& p) {
    visit(p);
    last_local_ = p.vertex;
  });
}

void BlockGeometry::encode(RangeEncoder& encoder, geometry::GridCoder& coder,
                           const std::function<void(geometry::Rule)>& coded) {
  plan([&](const geometry::PlannedVertex& p) {
    coder.encode(encoder, p, q_, top_);
    if (coded) coded(p.rule);
  });
}

bool BlockGeometry::decode(RangeDecoder& decoder, geometry::GridCoder& coder) {
  bool intact = true;
  plan([&](const geometry::PlannedVertex& p) {
    if (!intact) return;
    if (const auto value = coder.decode(decoder, p, q_, top_)) q_[p.vertex] = *value;
    else intact = false;
  });
  return intact;
}

void BlockGeometry::fill_boundary() {
  for (const std::uint32_t id : local_of_new_) {
    if (slot_of_[id] == kNone) continue;
    Vertex& v = boundary_.vertex(slot_of_[id]);
    if (v.block == boundary_.block && v.block_local == id) v.position = grid(q_[id]);
  }
  for (const std::uint32_t e : boundary_.created_edges()) {
    HalfEdge& edge = boundary_.edge(e);
    if (edge.block == boundary_.block && edge.across_local != kNone) edge.across = grid(q_[edge.across_local]);
  }
}

}  // namespace ps::streamcode
