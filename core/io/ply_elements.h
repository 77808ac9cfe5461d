#pragma once
// Internal to core/io: reading PLY elements into MeshSink events, written once for every
// encoding (Values is AsciiValues or BinaryValues<swap>, ply_values.h). Binary elements whose
// properties all have a fixed size, and little-endian faces in the common layout
// (uchar count, int or uint indices, nothing else), take fast paths that read the bytes
// directly after one bounds check per block or per face: no allocation per element and no
// virtual call per property, only the sink's one call per vertex or face.

#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "core/io/ply_header.h"
#include "core/io/ply_scalar.h"
#include "core/io/ply_strips.h"
#include "core/io/ply_values.h"
#include "core/mesh/mesh.h"

namespace ps::io::ply {

enum class Role : std::uint8_t { vertex, face, tristrips, extra };

// What one declared element is and how its properties are used.
struct ElementPlan {
  static constexpr std::int8_t kOther = -1;     // kept as a vertex / face property
  static constexpr std::int8_t kIndexList = 3;  // the face's or strip's vertex index list

  const Element* element = nullptr;
  Role role = Role::extra;
  std::vector<std::int8_t> slots;     // per property: 0, 1, 2 for x, y, z; kIndexList; kOther
  int index_list = -1;                // face / tristrips: the index list property
  std::uint64_t fixed_size = 0;       // binary bytes per instance when no property is a list, else 0
  std::uint64_t min_binary_size = 0;  // the fewest bytes one instance can take
  std::uint64_t min_ascii_size = 0;
};

template <typename Values>
inline constexpr bool kIsBinary = !std::is_same_v<Values, AsciiValues>;

// Element loops tell their Values how far they got once per this many instances (+1): often
// enough for the PageReleaser's 64 MiB steps, rare enough to cost nothing.
inline constexpr std::uint64_t kReleaseEvery = 4095;

// Reads a list's count and values, appending both (the flattening of VertexRecord).
template <typename Values>
void read_list(Values& in, const Property& property, std::vector<double>& out) {
  const std::uint64_t count = in.list_count(property);
  out.push_back(static_cast<double>(count));
  for (std::uint64_t i = 0; i < count; ++i) out.push_back(in.number(property, property.type));
}

// A vertex index just read, checked against the vertex count (the error names the element).
template <typename Values>
std::uint32_t checked_index(const Values& in, std::int64_t value, std::uint32_t vertex_count) {
  if (value < 0 || value >= static_cast<std::int64_t>(vertex_count)) {
    if (vertex_count == 0)
      in.fail_value("vertex index " + std::to_string(value) + " out of range, the file has no vertices");
    in.fail_value("vertex index " + std::to_string(value) + " out of range, expected 0 to " +
                  std::to_string(vertex_count - 1) + " (" + std::to_string(vertex_count) + " vertices)");
  }
  return static_cast<std::uint32_t>(value);
}

// ---------------------------------------------------------------------------------------
// Throws the truncation error for a fixed-size element block that does not fit: reads the
// first instance that is cut short value by value, so the message names its property.
template <bool kSwap>
void check_fixed_block(BinaryValues<kSwap>& in, const ElementPlan& plan) {
  const Element& element = *plan.element;
  const std::uint64_t whole = in.remaining() / plan.fixed_size;
  if (element.count <= whole) return;
  in.advance_to(in.position() + whole * plan.fixed_size);
  in.begin_instance(element, whole);
  for (const Property& property : element.properties) in.number(property, property.type);
}

// Binary elements without lists: one bounds check for the whole block, then a loop.
template <bool kSwap>
void read_fixed_vertices(BinaryValues<kSwap>& in, const ElementPlan& plan, MeshSink& sink) {
  const Element& element = *plan.element;
  const std::uint64_t stride = plan.fixed_size;
  check_fixed_block(in, plan);
  const char* at = in.data() + in.position();
  VertexRecord record;
  const bool plain_xyz =
      !kSwap && stride == 12 && plan.slots.size() == 3 && plan.slots[0] == 0 && plan.slots[1] == 1 &&
      plan.slots[2] == 2 && element.properties[0].type == ScalarType::float32 &&
      element.properties[1].type == ScalarType::float32 && element.properties[2].type == ScalarType::float32;
  if (plain_xyz) {
    for (std::uint64_t i = 0; i < element.count; ++i, at += 12) {
      if ((i & kReleaseEvery) == 0) in.release_before(static_cast<std::uint64_t>(at - in.data()));
      float xyz[3];
      std::memcpy(xyz, at, sizeof xyz);
      record.position = {xyz[0], xyz[1], xyz[2]};
      sink.vertex(record);
    }
  } else {
    std::vector<double> properties;
    properties.reserve(element.properties.size());
    for (std::uint64_t i = 0; i < element.count; ++i) {
      if ((i & kReleaseEvery) == 0) in.release_before(static_cast<std::uint64_t>(at - in.data()));
      properties.clear();
      const char* value = at;
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const ScalarType type = element.properties[p].type;
        const double v = load_scalar<kSwap>(value, type);
        value += scalar_type_size(type);
        const std::int8_t slot = plan.slots[p];
        if (slot >= 0) {
          record.position[static_cast<std::size_t>(slot)] = v;
        } else {
          properties.push_back(v);
        }
      }
      at += stride;
      record.properties = properties;
      sink.vertex(record);
    }
  }
  in.advance_to(in.position() + element.count * stride);
}

// Little-endian faces that hold only "list uchar int|uint vertex_indices". Signed indices are
// compared as unsigned there, which catches negative ones only while the vertex count fits in
// an int.
inline bool is_plain_face_layout(const ElementPlan& plan, std::uint32_t vertex_count) {
  if (plan.element->properties.size() != 1) return false;
  const Property& list = plan.element->properties[0];
  return list.count_type == ScalarType::uint8 &&
         (list.type == ScalarType::uint32 ||
          (list.type == ScalarType::int32 && vertex_count <= std::numeric_limits<std::int32_t>::max()));
}

// Throws the exact error for plain face `f` at `position`, found wrong by the fast loop:
// the checked reader re-reads it and reports the first problem at its offset.
[[noreturn]] inline void fail_plain_face(BinaryValues<false>& in, const Element& element, std::uint64_t f,
                                         std::uint64_t position, std::uint32_t vertex_count) {
  const Property& list = element.properties[0];
  in.advance_to(position);
  in.begin_instance(element, f);
  const std::uint64_t count = in.list_count(list);
  if (count < 3) in.fail_value(std::to_string(count) + " vertex indices, expected at least 3");
  for (std::uint64_t k = 0; k < count; ++k) checked_index(in, in.integer(list, list.type), vertex_count);
  in.fail_value("internal error: face found wrong but reads right");  // unreachable
}

inline void read_plain_faces(BinaryValues<false>& in, const ElementPlan& plan, std::uint32_t vertex_count,
                             MeshSink& sink) {
  const Element& element = *plan.element;
  const char* at = in.data() + in.position();
  const char* const end = at + in.remaining();
  std::uint32_t indices[255];
  FaceRecord record;
  // Indices compare as unsigned: a negative int is a huge uint and so out of range too.
  for (std::uint64_t f = 0; f < element.count; ++f) {
    if ((f & kReleaseEvery) == 0) in.release_before(static_cast<std::uint64_t>(at - in.data()));
    const std::size_t available = static_cast<std::size_t>(end - at);
    const std::uint32_t degree = available > 0 ? static_cast<std::uint8_t>(*at) : 0;
    bool ok = available > 0 && degree >= 3 && available - 1 >= std::size_t{degree} * 4;
    if (ok && degree == 3) {
      // Triangles: a fixed-size copy (a variable one costs more than the rest of the face).
      std::memcpy(indices, at + 1, 12);
      ok = (indices[0] < vertex_count) & (indices[1] < vertex_count) & (indices[2] < vertex_count);
    } else if (ok) {
      for (std::uint32_t k = 0; k < degree; ++k) {
        std::memcpy(&indices[k], at + 1 + 4 * k, 4);
        ok &= indices[k] < vertex_count;
      }
    }
    if (!ok) fail_plain_face(in, element, f, static_cast<std::uint64_t>(at - in.data()), vertex_count);
    record.vertices = std::span<const std::uint32_t>(indices, degree);
    sink.face(record);
    at += 1 + std::size_t{degree} * 4;
  }
  in.advance_to(static_cast<std::uint64_t>(at - in.data()));
}

// ---------------------------------------------------------------------------------------
template <typename Values>
void read_vertices(Values& in, const ElementPlan& plan, MeshSink& sink) {
  if constexpr (kIsBinary<Values>) {
    if (plan.fixed_size > 0) return read_fixed_vertices(in, plan, sink);
  }
  const Element& element = *plan.element;
  std::vector<double> properties;
  VertexRecord record;
  for (std::uint64_t i = 0; i < element.count; ++i) {
    if ((i & kReleaseEvery) == 0) in.release_before(in.position());
    in.begin_instance(element, i);
    properties.clear();
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      const Property& property = element.properties[p];
      if (property.is_list()) {
        read_list(in, property, properties);
        continue;
      }
      const double value = in.number(property, property.type);
      const std::int8_t slot = plan.slots[p];
      if (slot >= 0) {
        record.position[static_cast<std::size_t>(slot)] = value;
      } else {
        properties.push_back(value);
      }
    }
    in.end_instance();
    record.properties = properties;
    sink.vertex(record);
  }
}

template <typename Values>
void read_faces(Values& in, const ElementPlan& plan, std::uint32_t vertex_count, MeshSink& sink) {
  if constexpr (std::is_same_v<Values, BinaryValues<false>>) {
    if (is_plain_face_layout(plan, vertex_count)) return read_plain_faces(in, plan, vertex_count, sink);
  }
  const Element& element = *plan.element;
  std::vector<std::uint32_t> indices;
  std::vector<double> properties;
  FaceRecord record;
  for (std::uint64_t f = 0; f < element.count; ++f) {
    if ((f & kReleaseEvery) == 0) in.release_before(in.position());
    in.begin_instance(element, f);
    properties.clear();
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      const Property& property = element.properties[p];
      if (plan.slots[p] != ElementPlan::kIndexList) {
        if (property.is_list()) {
          read_list(in, property, properties);
        } else {
          properties.push_back(in.number(property, property.type));
        }
        continue;
      }
      const std::uint64_t count = in.list_count(property);
      if (count < 3) in.fail_value(std::to_string(count) + " vertex indices, expected at least 3");
      indices.resize(count);
      for (std::uint64_t k = 0; k < count; ++k)
        indices[k] = checked_index(in, in.integer(property, property.type), vertex_count);
    }
    in.end_instance();
    record.vertices = indices;
    record.properties = properties;
    sink.face(record);
  }
}

// The value that ends a strip: -1, or for an unsigned index type its all-ones value.
inline std::int64_t strip_restart_value(ScalarType type) {
  switch (type) {
    case ScalarType::uint8:
      return 0xff;
    case ScalarType::uint16:
      return 0xffff;
    case ScalarType::uint32:
      return 0xffffffff;
    default:
      return -1;
  }
}

// Unrolls every strip; emit(std::array<uint32_t, 3>) gets each proper triangle.
template <typename Values, typename Emit>
void read_strips(Values& in, const ElementPlan& plan, std::uint32_t vertex_count, StripCounts& counts,
                 Emit&& emit) {
  const Element& element = *plan.element;
  const Property& list = element.properties[static_cast<std::size_t>(plan.index_list)];
  const std::int64_t restart = strip_restart_value(list.type);
  StripAssembler strip(counts);
  for (std::uint64_t s = 0; s < element.count; ++s) {
    in.begin_instance(element, s);
    const std::uint64_t count = in.list_count(list);
    strip.restart();
    for (std::uint64_t k = 0; k < count; ++k) {
      const std::int64_t value = in.integer(list, list.type);
      if (value == restart) {
        strip.restart();
        continue;
      }
      strip.vertex(checked_index(in, value, vertex_count), emit);
    }
    in.end_instance();
  }
}

template <typename Values>
ExtraElement read_extra(Values& in, const ElementPlan& plan) {
  const Element& element = *plan.element;
  ExtraElement extra;
  extra.name = element.name;
  extra.count = element.count;
  extra.properties.resize(element.properties.size());
  for (std::size_t p = 0; p < element.properties.size(); ++p) {
    const Property& property = element.properties[p];
    PropertyColumn& column = extra.properties[p];
    column.spec = PropertySpec{property.name, property.type, property.count_type};
    // The count was checked against the bytes present, so this reservation is bounded.
    if (property.is_list()) {
      column.offsets.reserve(element.count + 1);
      column.offsets.push_back(0);
    } else {
      column.values.reserve(element.count);
    }
  }
  for (std::uint64_t i = 0; i < element.count; ++i) {
    in.begin_instance(element, i);
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      const Property& property = element.properties[p];
      PropertyColumn& column = extra.properties[p];
      if (!property.is_list()) {
        column.values.push_back(in.number(property, property.type));
        continue;
      }
      const std::uint64_t count = in.list_count(property);
      for (std::uint64_t k = 0; k < count; ++k) column.values.push_back(in.number(property, property.type));
      if (column.values.size() > std::numeric_limits<std::uint32_t>::max())
        in.fail_value("more than 2^32-1 values in list property '" + property.name + "'");
      column.offsets.push_back(static_cast<std::uint32_t>(column.values.size()));
    }
    in.end_instance();
  }
  return extra;
}

// Moves past an element without delivering it (to find where later elements start).
template <typename Values>
void skip_element(Values& in, const ElementPlan& plan) {
  const Element& element = *plan.element;
  if constexpr (kIsBinary<Values>) {
    if (plan.fixed_size > 0) {
      check_fixed_block(in, plan);
      in.advance_to(in.position() + element.count * plan.fixed_size);
      return;
    }
    for (std::uint64_t i = 0; i < element.count; ++i) {
      in.begin_instance(element, i);
      for (const Property& property : element.properties) {
        if (property.is_list()) {
          in.skip_values(property, in.list_count(property));
        } else {
          in.number(property, property.type);
        }
      }
    }
  } else {
    // One line per instance; its values are checked when it is read for real.
    for (std::uint64_t i = 0; i < element.count; ++i) in.begin_instance(element, i);
  }
}

}  // namespace ps::io::ply
