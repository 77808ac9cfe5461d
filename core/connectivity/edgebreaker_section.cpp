// The Edgebreaker traversal section (dissertation section 2.5): fan-triangulate the cut mesh,
// fill holes with dummy vertices, code CLERS labels; then the dummy vertices and the fan
// diagonals, which is what recovering the polygons costs (reported as polygon bits).
//
// Section layout: component sizes and labels (label_coding.h); the number of dummy vertices
// and their positions in decoded vertex order as increasing gaps; a raw bit "there are
// polygons"; then per interior side between real triangles, visited in decoded triangle order
// and side order, one adaptive bit "fan diagonal", in 18 contexts: how many diagonals the
// triangle and its neighbour already have (0, 1, 2+ each) and whether the neighbour is the
// next triangle decoded (the traversal usually walks straight on through a polygon's fan).

#include <algorithm>
#include <stdexcept>

#include "core/connectivity/edgebreaker.h"
#include "core/connectivity/label_coding.h"
#include "core/connectivity/mesh_sections.h"
#include "core/connectivity/polygon_recovery.h"

namespace ps::connectivity {
namespace {

namespace eb = edgebreaker;

std::vector<double> cumulative(std::span<const double> bits) {
  std::vector<double> sums(bits.size());
  double sum = 0;
  for (std::size_t i = 0; i < bits.size(); ++i) sums[i] = sum += bits[i];
  return sums;
}

// The diagonal bits, coded (encoder) or decoded (decoder) in the same visiting order.
class DiagonalCoder {
 public:
  explicit DiagonalCoder(const TriangleSoup& soup, std::span<const std::uint8_t> skip)
      : soup_(soup), skip_(skip), diagonals_(soup.triangle_count(), 0) {}

  template <typename Visit>
  void for_each_side(Visit visit) {
    const std::uint32_t triangles = static_cast<std::uint32_t>(soup_.triangle_count());
    for (std::uint32_t t = 0; t < triangles; ++t) {
      if (skip_[t]) continue;
      for (std::uint32_t s = 0; s < 3; ++s) {
        const std::uint32_t across = soup_.neighbors[3 * t + s];
        const std::uint32_t u = across / 3;
        if (u <= t || skip_[u]) continue;
        const std::uint32_t context = (std::min<std::uint32_t>(diagonals_[t], 2) * 3 + std::min<std::uint32_t>(diagonals_[u], 2)) * 2 +
                                      (u == t + 1 ? 1 : 0);
        if (visit(3 * t + s, across, models_[context])) {
          ++diagonals_[t];
          ++diagonals_[u];
        }
      }
    }
  }

 private:
  const TriangleSoup& soup_;
  std::span<const std::uint8_t> skip_;
  std::vector<std::uint32_t> diagonals_;
  BitModel models_[18];
};

}  // namespace

EncodedTraversal encode_edgebreaker(RangeEncoder& encoder, const SurfaceComplex& polygons, bool trace,
                                    TraversalNumbering numbering, std::uint8_t revision) {
  EncodedTraversal out;
  const ClosedTriangles closed = close_holes(fan_triangulate(polygons));
  const SurfaceComplex& m = closed.complex;
  // Trace numbers: real vertices as given, dummies after them; triangles report their polygon.
  std::vector<std::uint32_t> vertex_ids, face_ids;
  if (trace) {
    vertex_ids.resize(m.vertex_count);
    for (std::uint32_t v = 0; v < m.vertex_count; ++v)
      vertex_ids[v] = v < closed.real_vertex_count ? (numbering.vertices.empty() ? v : numbering.vertices[v])
                                                   : numbering.vertex_count + (v - closed.real_vertex_count);
    face_ids.resize(m.face_count);
    for (std::uint32_t t = 0; t < m.face_count; ++t) {
      const std::uint32_t face = closed.triangle_face[t];
      face_ids[t] = face == kNone ? kNoTraceId : numbering.faces.empty() ? face : numbering.faces[face];
    }
  }
  const eb::Traversal traversal = eb::encode(m, trace ? &out.trace : nullptr, {vertex_ids, face_ids});
  const double before = encoder.bits_spent();
  out.step_bits = cumulative(write_edgebreaker_labels(encoder, traversal.code, revision));
  out.label_bits = encoder.bits_spent() - before;
  out.components = traversal.code.component_sizes.size();
  out.holes = polygons.hole_count();
  for (const eb::Label& label : traversal.code.labels) {
    out.labels.push_back(eb::label_name(label));
    out.handles += label.op == eb::Op::M;
    out.splits += label.op == eb::Op::S;
  }

  // The triangles as the decoder will have them: encoder order, sides from each start.
  const std::uint32_t triangles = m.face_count;
  std::vector<std::uint32_t> order_of(triangles), side_of(m.halfedge_count());
  for (std::uint32_t j = 0; j < triangles; ++j) {
    order_of[traversal.triangle_order[j]] = j;
    std::uint32_t h = traversal.triangle_start[j];
    for (std::uint32_t s = 0; s < 3; ++s, h = m.next[h]) side_of[h] = s;
  }
  TriangleSoup soup;
  soup.vertices.resize(3 * triangles);
  soup.neighbors.resize(3 * triangles);
  std::vector<std::uint8_t> skip(triangles), diagonal(3 * triangles);
  for (std::uint32_t j = 0; j < triangles; ++j) {
    std::uint32_t h = traversal.triangle_start[j];
    skip[j] = closed.triangle_face[traversal.triangle_order[j]] == kNone;
    for (std::uint32_t s = 0; s < 3; ++s, h = m.next[h]) {
      const std::uint32_t across = SurfaceComplex::opposite(h);
      soup.vertices[3 * j + s] = m.origin[h];
      soup.neighbors[3 * j + s] = 3 * order_of[m.cell[across]] + side_of[across];
      diagonal[3 * j + s] = closed.is_diagonal[h / 2];
    }
  }

  const double polygon_start = encoder.bits_spent();
  // Dummy vertices, by their place in decoded (first reference) order.
  std::vector<std::uint32_t> dummies;
  {
    std::vector<std::uint8_t> seen(m.vertex_count, 0);
    std::uint32_t next = 0;
    for (const std::uint32_t v : soup.vertices) {
      if (seen[v]) continue;
      seen[v] = 1;
      if (v >= closed.real_vertex_count) dummies.push_back(next);
      ++next;
    }
  }
  EscapeIntegerModel dummy_model;
  dummy_model.encode(encoder, static_cast<std::uint32_t>(dummies.size()));
  for (std::size_t d = 0; d < dummies.size(); ++d)
    dummy_model.encode(encoder, dummies[d] - (d ? dummies[d - 1] + 1 : 0));
  const bool any_diagonal = std::find(diagonal.begin(), diagonal.end(), 1) != diagonal.end();
  encoder.encode_bits(any_diagonal ? 1 : 0, 1);
  if (any_diagonal) {
    DiagonalCoder coder(soup, skip);
    coder.for_each_side([&](std::uint32_t side, std::uint32_t, BitModel& model) {
      model.encode(encoder, diagonal[side] != 0);
      return diagonal[side] != 0;
    });
  }
  out.polygon_bits = encoder.bits_spent() - polygon_start;

  // The polygons, merged exactly as the decoder will.
  Polygons merged;
  std::vector<std::uint32_t> triangle_polygon;
  const std::string problem = merge_triangles(soup, skip, diagonal, merged, &triangle_polygon);
  if (!problem.empty()) throw std::logic_error("edgebreaker: own fans do not merge: " + problem);
  out.faces.offsets = merged.offsets;
  out.faces.vertices = merged.vertices;
  out.cut_face.assign(merged.count(), kNone);
  for (std::uint32_t j = 0; j < triangles; ++j) {
    const std::uint32_t p = triangle_polygon[j];
    if (p != kNone && out.cut_face[p] == kNone) out.cut_face[p] = closed.triangle_face[traversal.triangle_order[j]];
  }
  out.rotation.resize(merged.count());
  for (std::size_t p = 0; p < merged.count(); ++p) {
    const std::uint32_t face = out.cut_face[p];
    const std::uint32_t first = polygons.origin[polygons.cell_start[face]];
    const std::uint32_t degree = merged.offsets[p + 1] - merged.offsets[p];
    if (degree != polygons.cell_size[face]) throw std::logic_error("edgebreaker: merged polygon has the wrong degree");
    std::uint32_t r = 0;
    while (r < degree && merged.vertices[merged.offsets[p] + r] != first) ++r;
    if (r == degree) throw std::logic_error("edgebreaker: merged polygon lost its first corner");
    out.rotation[p] = r;
  }
  return out;
}

DecodedTraversal decode_edgebreaker(RangeDecoder& decoder, const TraversalLimits& limits, const StreamPlace& place,
                                    bool trace, std::uint8_t revision) {
  DecodedTraversal out;
  const std::uint64_t max_triangles = 2 * limits.corners + 2;
  const EdgebreakerLabels labels = read_edgebreaker_labels(decoder, max_triangles, place.source, place.offset, revision);
  TraceRecorder triangle_trace;
  const eb::DecodedTriangles decoded = eb::decode(labels.labels, labels.component_sizes,
                                                  {max_triangles, 2 * limits.corners + 2}, place.source,
                                                  trace ? &triangle_trace : nullptr);
  const auto fail = [&](const std::string& message) {
    throw Error(place.source, Location::byte(place.offset + decoder.bytes_read()), "Edgebreaker: " + message);
  };
  const std::uint32_t triangles = static_cast<std::uint32_t>(decoded.triangle_count());

  EscapeIntegerModel dummy_model;
  const std::uint32_t dummy_count = dummy_model.decode(decoder);
  if (dummy_count > decoded.vertex_count) fail("more dummy vertices than vertices");
  std::vector<std::uint8_t> is_dummy(decoded.vertex_count, 0);
  std::uint64_t next = 0;
  for (std::uint32_t d = 0; d < dummy_count; ++d) {
    next += dummy_model.decode(decoder);
    if (next >= decoded.vertex_count) fail("dummy vertex out of range");
    is_dummy[next++] = 1;
  }
  std::vector<std::uint8_t> skip(triangles, 0), diagonal(3 * triangles, 0);
  for (std::uint32_t t = 0; t < triangles; ++t)
    for (std::uint32_t s = 0; s < 3; ++s) skip[t] |= is_dummy[decoded.vertices[3 * t + s]];
  TriangleSoup soup;
  soup.vertices = decoded.vertices;
  soup.neighbors = decoded.neighbors;
  if (decoder.decode_bits(1)) {
    DiagonalCoder coder(soup, skip);
    coder.for_each_side([&](std::uint32_t side, std::uint32_t across, BitModel& model) {
      const bool is_diagonal = model.decode(decoder);
      diagonal[side] = diagonal[across] = is_diagonal ? 1 : 0;
      return is_diagonal;
    });
  }
  decoder.require_intact(place.source, place.offset, "Edgebreaker polygons");

  Polygons merged;
  std::vector<std::uint32_t> triangle_polygon;
  const std::string problem = merge_triangles(soup, skip, diagonal, merged, &triangle_polygon);
  if (!problem.empty()) fail(problem);
  out.faces.offsets = std::move(merged.offsets);
  out.faces.vertices = std::move(merged.vertices);
  // Triangle-level vertices -> polygon-level (first reference along the polygons).
  std::vector<std::uint32_t> polygon_vertex(decoded.vertex_count, kNone);
  for (std::uint32_t& v : out.faces.vertices) {
    if (polygon_vertex[v] == kNone) polygon_vertex[v] = out.cut_vertex_count++;
    v = polygon_vertex[v];
  }
  if (out.cut_vertex_count + dummy_count != decoded.vertex_count) fail("a vertex belongs to no polygon");
  out.dummy_count = dummy_count;
  if (trace) {
    std::uint32_t dummy_rank = 0;
    for (std::uint32_t v = 0; v < decoded.vertex_count; ++v)
      if (is_dummy[v]) polygon_vertex[v] = out.cut_vertex_count + dummy_rank++;
    TraceRecorder::Replay replay;
    replay.vertex_map = polygon_vertex;
    replay.face_map = triangle_polygon;
    replay.unique_faces = true;
    triangle_trace.replay(out.trace, replay);
    std::vector<double> reversed(labels.bits.rbegin(), labels.bits.rend());
    out.step_bits = cumulative(reversed);
  }
  return out;
}

}  // namespace ps::connectivity
