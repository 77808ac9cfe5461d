// Stitching of cut copies (dissertation section 4.3), set-aside faces and the optional input
// order: the parts of the connectivity stream that follow the traversal.

#include "core/connectivity/mesh_sections.h"

#include <algorithm>
#include <stdexcept>

namespace ps::connectivity {
namespace {

[[noreturn]] void corrupt(const StreamPlace& place, const RangeDecoder& decoder, const std::string& message) {
  throw Error(place.source, Location::byte(place.offset + decoder.bytes_read()), message);
}

}  // namespace

std::vector<std::uint32_t> renumber_by_first_reference(FaceCycles& faces, std::uint32_t vertex_count) {
  std::vector<std::uint32_t> canonical(vertex_count, kNone);
  std::vector<std::uint32_t> order;
  for (std::uint32_t& v : faces.vertices) {
    if (canonical[v] == kNone) {
      canonical[v] = static_cast<std::uint32_t>(order.size());
      order.push_back(v);
    }
    v = canonical[v];
  }
  return order;
}

void sort_free_positions(const IndexedMesh& mesh, const GeometryOptions& options,
                         std::vector<std::uint32_t>& decoded_to_input) {
  if (options.lossless) return;
  std::vector<std::uint8_t> in_face(mesh.vertex_count(), 0);  // input numbering
  for (const std::uint32_t v : mesh.face_vertices) in_face[v] = 1;
  if (std::find(in_face.begin(), in_face.end(), 0) == in_face.end()) return;  // the common case
  const std::size_t n = decoded_to_input.size();
  std::vector<std::array<double, 3>> positions(n);
  std::vector<std::uint8_t> referenced(n);  // decoded numbering
  for (std::size_t j = 0; j < n; ++j) {
    positions[j] = mesh.positions[decoded_to_input[j]];
    referenced[j] = in_face[decoded_to_input[j]];
  }
  const std::vector<std::uint32_t> order = free_position_order(positions, referenced, options);
  if (order.empty()) return;
  std::vector<std::uint32_t> sorted(n);
  for (std::size_t j = 0; j < n; ++j) sorted[j] = decoded_to_input[order[j]];
  decoded_to_input = std::move(sorted);
}

std::vector<std::uint32_t> write_stitching(RangeEncoder& encoder, std::span<const std::uint32_t> original_of,
                                           std::uint32_t position_count, bool has_copies) {
  encoder.encode_bits(has_copies ? 1 : 0, 1);
  std::vector<std::uint32_t> position_of(position_count, kNone);
  std::vector<std::uint32_t> positions;
  BitModel earlier;
  for (const std::uint32_t original : original_of) {
    if (position_of[original] == kNone) {
      position_of[original] = static_cast<std::uint32_t>(positions.size());
      positions.push_back(original);
      if (has_copies) earlier.encode(encoder, false);
    } else {
      if (!has_copies) throw std::logic_error("stitching: a copy without has_copies");
      earlier.encode(encoder, true);
      encoder.encode_uniform(position_of[original], static_cast<std::uint32_t>(positions.size() - 1));
    }
  }
  return positions;
}

std::vector<std::uint32_t> read_stitching(RangeDecoder& decoder, std::uint32_t cut_vertex_count,
                                          std::uint32_t position_count, std::uint32_t& referenced,
                                          const StreamPlace& place) {
  const bool has_copies = decoder.decode_bits(1) != 0;
  std::vector<std::uint32_t> position(cut_vertex_count);
  if (!has_copies) {
    if (cut_vertex_count > position_count) corrupt(place, decoder, "faces use more vertices than the mesh has");
    for (std::uint32_t c = 0; c < cut_vertex_count; ++c) position[c] = c;
    referenced = cut_vertex_count;
    return position;
  }
  BitModel earlier;
  std::uint32_t count = 0;
  for (std::uint32_t c = 0; c < cut_vertex_count; ++c) {
    if (!earlier.decode(decoder)) {
      if (count >= position_count) corrupt(place, decoder, "faces use more vertices than the mesh has");
      position[c] = count++;
    } else {
      if (count == 0) corrupt(place, decoder, "vertex copy before any vertex");
      position[c] = decoder.decode_uniform(count - 1);
    }
  }
  decoder.require_intact(place.source, place.offset, "vertex stitching");
  referenced = count;
  return position;
}

void write_set_aside(RangeEncoder& encoder, const FaceCycles& faces, std::uint32_t position_count) {
  EscapeIntegerModel counts, degrees;
  counts.encode(encoder, static_cast<std::uint32_t>(faces.count()));
  for (std::size_t f = 0; f < faces.count(); ++f) {
    degrees.encode(encoder, faces.offsets[f + 1] - faces.offsets[f]);
    for (std::uint32_t c = faces.offsets[f]; c < faces.offsets[f + 1]; ++c)
      encoder.encode_uniform(faces.vertices[c], position_count - 1);
  }
}

FaceCycles read_set_aside(RangeDecoder& decoder, std::uint32_t position_count, std::uint64_t max_faces,
                          std::uint64_t max_corners, const StreamPlace& place) {
  EscapeIntegerModel counts, degrees;
  const std::uint32_t count = counts.decode(decoder);
  if (count > max_faces) corrupt(place, decoder, "more set-aside faces than the mesh declares");
  FaceCycles faces;
  std::uint64_t corners = 0;
  for (std::uint32_t f = 0; f < count; ++f) {
    const std::uint32_t degree = degrees.decode(decoder);
    corners += degree;
    if (corners > max_corners) corrupt(place, decoder, "more corners than the mesh declares");
    if (degree > 0 && position_count == 0) corrupt(place, decoder, "face references a vertex of an empty mesh");
    // Checked per corner, not per face: a damaged degree of millions would otherwise decode
    // (and store) millions of invented corners before the face's end noticed the overrun.
    for (std::uint32_t c = 0; c < degree; ++c) {
      faces.vertices.push_back(decoder.decode_uniform(position_count - 1));
      if (decoder.overrun()) decoder.require_intact(place.source, place.offset, "set-aside faces");
    }
    faces.offsets.push_back(static_cast<std::uint32_t>(faces.vertices.size()));
    decoder.require_intact(place.source, place.offset, "set-aside faces");
  }
  return faces;
}

void write_order(RangeEncoder& encoder, const Order& order, const FaceCycles& faces) {
  const std::uint32_t positions = static_cast<std::uint32_t>(order.position_original.size());
  for (const std::uint32_t v : order.position_original) encoder.encode_uniform(v, positions - 1);
  const std::uint32_t face_count = static_cast<std::uint32_t>(faces.count());
  for (std::uint32_t f = 0; f < face_count; ++f) {
    encoder.encode_uniform(order.face_original[f], face_count - 1);
    const std::uint32_t degree = faces.offsets[f + 1] - faces.offsets[f];
    if (degree > 1) encoder.encode_uniform(order.face_rotation[f], degree - 1);
  }
}

Order read_order(RangeDecoder& decoder, std::uint32_t position_count, const FaceCycles& faces, const StreamPlace& place) {
  Order order;
  std::vector<std::uint8_t> seen(position_count, 0);
  order.position_original.reserve(position_count);
  for (std::uint32_t p = 0; p < position_count; ++p) {
    const std::uint32_t v = decoder.decode_uniform(position_count - 1);
    if (seen[v]++) corrupt(place, decoder, "vertex order is not a permutation");
    order.position_original.push_back(v);
  }
  const std::uint32_t face_count = static_cast<std::uint32_t>(faces.count());
  seen.assign(face_count, 0);
  order.face_original.reserve(face_count);
  order.face_rotation.reserve(face_count);
  for (std::uint32_t f = 0; f < face_count; ++f) {
    const std::uint32_t original = decoder.decode_uniform(face_count - 1);
    if (seen[original]++) corrupt(place, decoder, "face order is not a permutation");
    order.face_original.push_back(original);
    const std::uint32_t degree = faces.offsets[f + 1] - faces.offsets[f];
    order.face_rotation.push_back(degree > 1 ? decoder.decode_uniform(degree - 1) : 0);
  }
  decoder.require_intact(place.source, place.offset, "vertex and face order");
  return order;
}

}  // namespace ps::connectivity
