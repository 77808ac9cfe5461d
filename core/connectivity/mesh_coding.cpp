// Coding a whole IndexedMesh: cut to a manifold (core/halfedge), traverse with the degree
// coder, Face Fixer or Edgebreaker, then stitch the cut copies back (dissertation section 4.3), code the set-aside
// faces and optionally the input order. Positions follow, coded by core/geometry along the
// decoded faces; everything else the mesh holds goes into the attribute section (core/compress)
// in decoded order.

#include <bit>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "core/common/error.h"
#include "core/compress/compress.h"
#include "core/connectivity/connectivity.h"
#include "core/connectivity/degree_coder.h"
#include "core/connectivity/mesh_sections.h"
#include "core/halfedge/halfedge.h"

namespace ps {
namespace {

using namespace connectivity;

static_assert(static_cast<int>(ConnectivityOptions::Focus::current) == static_cast<int>(degree::Focus::current) &&
              static_cast<int>(ConnectivityOptions::Focus::zero_slot) == static_cast<int>(degree::Focus::zero) &&
              static_cast<int>(ConnectivityOptions::Focus::zero_or_one_slot) ==
                  static_cast<int>(degree::Focus::zero_or_one) &&
              static_cast<int>(ConnectivityOptions::Focus::breadth_first) ==
                  static_cast<int>(degree::Focus::breadth_first));

bool fits_float(double value) {
  const float narrowed = static_cast<float>(value);
  return std::bit_cast<std::uint64_t>(static_cast<double>(narrowed)) == std::bit_cast<std::uint64_t>(value);
}

// Lossless: the positions as coded (float32 rounds them first) and the type they decode to.
ScalarType lossless_precision(const IndexedMesh& mesh, ConnectivityOptions::Positions wanted) {
  if (wanted == ConnectivityOptions::Positions::float32) return ScalarType::float32;
  if (wanted == ConnectivityOptions::Positions::float64) return ScalarType::float64;
  for (const auto& p : mesh.positions)
    if (!fits_float(p[0]) || !fits_float(p[1]) || !fits_float(p[2])) return ScalarType::float64;
  return ScalarType::float32;
}

// Positions in decoded order, coded along the decoded faces.
CodedGeometry code_positions(const IndexedMesh& mesh, std::span<const std::uint32_t> decoded_to_input,
                             const FaceCycles& faces, const ConnectivityOptions& options, ScalarType& type,
                             GeometryStats* stats) {
  GeometryOptions geometry = options.geometry;
  std::vector<std::array<double, 3>> positions;
  positions.reserve(decoded_to_input.size());
  for (const std::uint32_t v : decoded_to_input) positions.push_back(mesh.positions[v]);
  if (geometry.lossless) {
    type = lossless_precision(mesh, options.positions);
    if (type == ScalarType::float32)
      for (auto& p : positions)
        for (double& x : p) x = static_cast<float>(x);
  } else {
    type = geometry.convention == QuantizationConvention::draco ? ScalarType::float32 : ScalarType::float64;
    for (std::size_t v = 0; v < mesh.vertex_count(); ++v)  // in the input's numbering for the message
      for (const double x : mesh.positions[v])
        if (!std::isfinite(x) || (geometry.convention == QuantizationConvention::draco && !std::isfinite(float(x))))
          throw Error({}, Location::element(v), "geometry: cannot quantize a non-finite coordinate");
  }
  return encode_geometry(positions, {faces.offsets, faces.vertices}, geometry, stats);
}

}  // namespace

std::string_view connectivity_coder_name(ConnectivityCoder coder) {
  switch (coder) {
    case ConnectivityCoder::face_fixer: return "facefixer";
    case ConnectivityCoder::face_fixer_decoder_order: return "facefixer-reverse";
    case ConnectivityCoder::edgebreaker: return "edgebreaker";
    case ConnectivityCoder::face_fixer_quad_grids: return "facefixer-grids";
    case ConnectivityCoder::degree: return "degree";
  }
  return "unknown";
}

std::optional<ConnectivityCoder> connectivity_coder_from_name(std::string_view name) {
  for (const ConnectivityCoder coder : {ConnectivityCoder::face_fixer, ConnectivityCoder::face_fixer_decoder_order,
                                        ConnectivityCoder::edgebreaker, ConnectivityCoder::face_fixer_quad_grids,
                                        ConnectivityCoder::degree})
    if (name == connectivity_coder_name(coder)) return coder;
  return std::nullopt;
}

EncodedTraversal connectivity::encode_traversal(RangeEncoder& encoder, const SurfaceComplex& complex,
                                  const ConnectivityOptions& options, std::uint64_t corners, bool trace,
                                  TraversalNumbering numbering) {
  switch (options.coder) {
    case ConnectivityCoder::edgebreaker:
      return encode_edgebreaker(encoder, complex, trace, numbering, options.revision);
    case ConnectivityCoder::degree:
      return encode_degree(encoder, complex, static_cast<degree::Focus>(options.focus), corners, trace, numbering,
                           options.revision, options.seal_holes);
    default:
      return encode_face_fixer(encoder, complex, options.coder == ConnectivityCoder::face_fixer_decoder_order, trace,
                               numbering, options.coder == ConnectivityCoder::face_fixer_quad_grids, options.revision);
  }
}

CodedMesh encode_mesh(const IndexedMesh& mesh, const ConnectivityOptions& options, TraceObserver* trace,
                      ConnectivityStats* stats) {
  if (mesh.vertex_count() >= kNone || mesh.face_count() >= kNone)
    throw Error("connectivity: more than 2^32 - 2 vertices or faces cannot be coded");
  const std::uint32_t position_count = static_cast<std::uint32_t>(mesh.vertex_count());
  const HalfEdgeMesh cut(mesh);
  const SurfaceComplex complex = complex_from_openmesh(cut.mesh());

  RangeEncoder encoder;
  const TraversalNumbering numbering{cut.cut_to_original(), cut.face_to_original(), position_count};
  EncodedTraversal traversal =
      encode_traversal(encoder, complex, options, mesh.corner_count(), trace != nullptr, numbering);

  // Decoded cut vertices, then the positions they stitch to.
  FaceCycles kept = traversal.faces;
  const std::vector<std::uint32_t> cut_order = renumber_by_first_reference(kept, complex.vertex_count);
  std::vector<std::uint32_t> original_of(cut_order.size());
  for (std::size_t c = 0; c < cut_order.size(); ++c) original_of[c] = cut.cut_to_original()[cut_order[c]];
  const bool has_copies = cut.mesh().n_vertices() > mesh.vertex_count();
  double mark = encoder.bits_spent();
  std::vector<std::uint32_t> positions = write_stitching(encoder, original_of, position_count, has_copies);
  const double stitch_bits = encoder.bits_spent() - mark;
  std::vector<std::uint32_t> position_index(position_count, kNone);
  for (std::uint32_t p = 0; p < positions.size(); ++p) position_index[positions[p]] = p;
  for (std::uint32_t v = 0; v < position_count; ++v) {
    if (position_index[v] != kNone) continue;
    position_index[v] = static_cast<std::uint32_t>(positions.size());
    positions.push_back(v);
  }
  // position_index is read below for face corners only, which this does not move.
  sort_free_positions(mesh, options.geometry, positions);

  // All output faces in position indices: traversed, then set aside.
  FaceCycles output;
  for (std::size_t f = 0; f < kept.count(); ++f)
    for (std::uint32_t c = kept.offsets[f]; c < kept.offsets[f + 1]; ++c)
      output.vertices.push_back(position_index[original_of[kept.vertices[c]]]);
  output.offsets = kept.offsets;
  FaceCycles set_aside;
  std::vector<std::uint32_t> cycle;
  for (std::size_t i = 0; i < cut.set_aside().size(); ++i) {
    cycle.clear();
    for (const IndexedMesh::Index v : cut.set_aside_vertices(i)) cycle.push_back(position_index[v]);
    set_aside.add(cycle);
    output.add(cycle);
  }
  mark = encoder.bits_spent();
  write_set_aside(encoder, set_aside, position_count);
  const double other_bits = encoder.bits_spent() - mark;
  mark = encoder.bits_spent();
  // The decoded order: stored with keep_order, and the order the attribute section follows.
  Order order;
  order.position_original = positions;
  for (std::size_t f = 0; f < kept.count(); ++f) {
    order.face_original.push_back(cut.face_to_original()[traversal.cut_face[f]]);
    order.face_rotation.push_back(traversal.rotation[f]);
  }
  for (const SetAsideFace& face : cut.set_aside()) {
    order.face_original.push_back(face.face);
    order.face_rotation.push_back(0);
  }
  if (options.keep_order) write_order(encoder, order, output);
  const double order_bits = encoder.bits_spent() - mark;

  CodedMesh coded;
  coded.coder = options.coder;
  if (options.revision > kLatestConnectivityRevision) throw std::logic_error("unknown connectivity revision");
  coded.revision = options.revision;
  coded.keeps_order = options.keep_order;
  coded.vertex_count = position_count;
  coded.face_count = static_cast<std::uint32_t>(mesh.face_count());
  coded.corner_count = mesh.corner_count();
  coded.connectivity = encoder.finish();
  GeometryStats geometry_stats;
  coded.geometry = code_positions(mesh, positions, output, options, coded.position_type, &geometry_stats);

  // keep_order decodes in the input order: the section then needs no permutation.
  coded.attributes = write_attributes(
      mesh,
      options.keep_order ? DecodedOrder{}
                         : DecodedOrder{std::move(order.position_original), std::move(order.face_original),
                                        std::move(order.face_rotation)},
      coded.position_type);

  if (trace) {
    TraceRecorder::Replay replay;
    replay.bits = traversal.step_bits;
    TraceHeader header = traversal.trace.header();
    header.coder = connectivity_coder_name(options.coder);
    header.vertex_count = position_count;
    header.face_count = mesh.face_count();
    replay.header = &header;
    traversal.trace.replay(*trace, replay);
  }
  if (stats) {
    *stats = {};
    stats->vertices = position_count;
    stats->faces = mesh.face_count();
    stats->corners = mesh.corner_count();
    stats->components = traversal.components;
    stats->holes = traversal.holes;
    stats->handles = traversal.handles;
    stats->quad_grids = traversal.quad_grids;
    stats->splits = traversal.splits;
    stats->merges = traversal.handles;
    stats->cut_copies = cut.mesh().n_vertices() - mesh.vertex_count();
    stats->set_aside_faces = cut.set_aside().size();
    stats->labels = traversal.labels.size();
    for (const std::string& label : traversal.labels) ++stats->label_counts[label];
    stats->label_bits = traversal.label_bits;
    stats->polygon_bits = traversal.polygon_bits;
    stats->stitch_bits = stitch_bits;
    stats->other_bits = other_bits;
    stats->order_bits = order_bits;
    stats->connectivity_bytes = coded.connectivity.size();
    stats->geometry = geometry_stats;
    stats->attribute_bytes = coded.attributes.size();
  }
  return coded;
}

IndexedMesh decode_mesh(const CodedMesh& coded, const std::string& source, TraceObserver* trace) {
  const auto fail = [&](const std::string& message) { throw Error(source, Location::none(), message); };
  if (connectivity_coder_name(coded.coder) == "unknown") fail("unknown connectivity coder");
  if (coded.position_type != ScalarType::float32 && coded.position_type != ScalarType::float64)
    fail("positions must be float32 or float64");
  const std::uint64_t geometry_offset =
      coded_mesh_geometry_offset(coded) + geometry_header_size(coded.geometry.mode);
  require_geometry_can_hold(coded.geometry, coded.vertex_count, source, geometry_offset);
  if (coded.vertex_count >= kNone || coded.face_count >= kNone || coded.corner_count >= kNone)
    fail("counts beyond 32 bits");
  // Adaptive models make a run of likely symbols nearly free, so a few hundred bytes can decode
  // to tens of millions of corners (fuzz_pscm: a 284-byte file took 31 s and 2.4 GB before
  // its error). No honest file comes near the bound: a 1M-quad grid, as regular as meshes get,
  // has 1,267 corners per byte; 100,000 copies of one triangle 5.
  const std::uint64_t coded_bytes = coded.connectivity.size() + coded.geometry.stream.size() + coded.attributes.size();
  if (coded.corner_count > kMaxCornersPerByte * (coded_bytes + 1) || coded.face_count > coded.corner_count)
    fail("the header declares " + std::to_string(coded.face_count) + " faces with " +
         std::to_string(coded.corner_count) + " corners, more than " + std::to_string(coded_bytes) +
         " coded bytes can hold (at most " + std::to_string(kMaxCornersPerByte) + " corners per byte, a face at least one)");

  RangeDecoder decoder(coded.connectivity);
  const StreamPlace place{source, 0};
  const TraversalLimits limits{coded.face_count, coded.corner_count};
  DecodedTraversal traversal;
  switch (coded.coder) {
    case ConnectivityCoder::edgebreaker:
      traversal = decode_edgebreaker(decoder, limits, place, trace != nullptr, coded.revision);
      break;
    case ConnectivityCoder::degree:
      traversal = decode_degree(decoder, limits, place, trace != nullptr, coded.revision);
      break;
    default:
      traversal = decode_face_fixer(decoder, coded.coder == ConnectivityCoder::face_fixer_decoder_order, limits, place,
                                    trace != nullptr, coded.revision);
  }
  const std::uint32_t positions = coded.vertex_count;
  std::uint32_t referenced = 0;
  const std::vector<std::uint32_t> position_of =
      read_stitching(decoder, traversal.cut_vertex_count, positions, referenced, place);
  const std::size_t kept_faces = traversal.faces.count();
  const std::uint64_t kept_corners = traversal.faces.vertices.size();
  if (kept_faces > coded.face_count || kept_corners > coded.corner_count)
    fail("connectivity has more faces or corners than declared");
  const FaceCycles set_aside =
      read_set_aside(decoder, positions, coded.face_count - kept_faces, coded.corner_count - kept_corners, place);
  if (kept_faces + set_aside.count() != coded.face_count || kept_corners + set_aside.vertices.size() != coded.corner_count)
    throw Error(source, Location::byte(decoder.bytes_read()), "connectivity does not have the declared faces and corners");

  // The traversal's cycles become the output's, mapped to positions in place (the counts were
  // just checked against what was decoded, so reserving the declared corners is safe).
  FaceCycles output;
  output.vertices = std::move(traversal.faces.vertices);
  for (std::uint32_t& c : output.vertices) c = position_of[c];
  output.vertices.reserve(coded.corner_count);
  output.offsets = std::move(traversal.faces.offsets);
  output.offsets.reserve(std::size_t(coded.face_count) + 1);
  for (std::size_t f = 0; f < set_aside.count(); ++f)
    output.add({set_aside.vertices.data() + set_aside.offsets[f], set_aside.offsets[f + 1] - set_aside.offsets[f]});
  Order order;
  if (coded.keeps_order) order = read_order(decoder, positions, output, place);
  decoder.require_intact(source, 0, "connectivity");
  if (!decoder.consumed_exactly())
    throw Error(source, Location::byte(decoder.bytes_read()), "connectivity stream has bytes after its end");

  std::vector<std::array<double, 3>> decoded = decode_geometry(
      coded.geometry, positions, {output.offsets, output.vertices}, source, geometry_offset);
  IndexedMesh mesh;
  mesh.position_type = coded.position_type;
  if (coded.keeps_order) {
    mesh.positions.resize(positions);
    for (std::uint32_t p = 0; p < positions; ++p) mesh.positions[order.position_original[p]] = decoded[p];
  } else {
    mesh.positions = std::move(decoded);
  }
  if (!coded.keeps_order) {
    mesh.face_offsets = std::move(output.offsets);
    mesh.face_vertices = std::move(output.vertices);
  } else {
    // Faces back to their input places, cycles back to their first corner.
    const std::size_t faces = output.count();
    std::vector<std::uint32_t> decoded_of(faces);
    for (std::size_t f = 0; f < faces; ++f) decoded_of[order.face_original[f]] = static_cast<std::uint32_t>(f);
    mesh.face_vertices.reserve(output.vertices.size());
    for (std::size_t original = 0; original < faces; ++original) {
      const std::uint32_t f = decoded_of[original];
      const std::uint32_t begin = output.offsets[f], degree = output.offsets[f + 1] - begin;
      for (std::uint32_t i = 0; i < degree; ++i)
        mesh.face_vertices.push_back(order.position_original[output.vertices[begin + (i + order.face_rotation[f]) % degree]]);
      mesh.face_offsets.push_back(static_cast<std::uint32_t>(mesh.face_vertices.size()));
    }
  }

  read_attributes(coded.attributes, mesh, source, coded_mesh_attributes_offset(coded));

  if (trace) {
    // Decoded cut vertices -> positions -> input vertices; Edgebreaker's dummies after them.
    std::vector<std::uint32_t> vertex_map(traversal.cut_vertex_count + traversal.dummy_count);
    for (std::uint32_t c = 0; c < traversal.cut_vertex_count; ++c)
      vertex_map[c] = coded.keeps_order ? order.position_original[position_of[c]] : position_of[c];
    for (std::uint32_t d = 0; d < traversal.dummy_count; ++d) vertex_map[traversal.cut_vertex_count + d] = positions + d;
    std::vector<std::uint32_t> face_map;
    if (coded.keeps_order) face_map.assign(order.face_original.begin(), order.face_original.begin() + kept_faces);
    TraceHeader header = traversal.trace.header();
    header.coder = connectivity_coder_name(coded.coder);
    header.vertex_count = positions;
    header.face_count = coded.face_count;
    TraceRecorder::Replay replay;
    replay.vertex_map = vertex_map;
    replay.face_map = face_map;
    replay.bits = traversal.step_bits;
    replay.header = &header;
    traversal.trace.replay(*trace, replay);
  }
  return mesh;
}

}  // namespace ps
