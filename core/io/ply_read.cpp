// PLY reader: header, element roles, size checks before anything is allocated, and the order
// in which elements become events (vertices before faces, whatever the file's order).

#include <bit>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/io/formats.h"
#include "core/io/ply_elements.h"
#include "core/io/ply_header.h"
#include "core/io/ply_values.h"

namespace ps::io {
namespace {

using namespace ply;

static_assert(std::endian::native == std::endian::little, "the PLY fast paths assume a little-endian host");

struct Layout {
  Header header;
  std::vector<ElementPlan> plans;  // one per header element, same order
  int vertex = -1;                 // element indices by role, -1 when absent
  int face = -1;
  int strips = -1;
  std::uint32_t vertex_count = 0;
  MeshHeader mesh_header;
  std::vector<std::string> warnings;
};

[[noreturn]] void fail_at(const std::string& name, std::uint64_t line, const std::string& message) {
  throw Error(name, Location::line(line), message);
}

// Finds the index list of a face or tristrips element.
int find_index_list(const Element& element, const std::string& name) {
  int list = element.find("vertex_indices");
  if (list < 0) list = element.find("vertex_index");
  if (list < 0)
    fail_at(name, element.line,
            "element '" + element.name + "' has no 'vertex_indices' (or 'vertex_index') list property");
  const Property& property = element.properties[static_cast<std::size_t>(list)];
  if (!property.is_list() || !is_integer(property.type))
    fail_at(name, property.line,
            "property '" + property.name + "' of element '" + element.name +
                "' must be a list of an integer type");
  return list;
}

ElementPlan plan_element(const Element& element, const std::string& name) {
  ElementPlan plan;
  plan.element = &element;
  plan.slots.assign(element.properties.size(), ElementPlan::kOther);
  if (element.count > 0 && element.properties.empty())
    fail_at(name, element.line,
            "element '" + element.name + "' declares " + std::to_string(element.count) +
                " instances but no properties");

  if (element.name == "vertex") {
    plan.role = Role::vertex;
    for (int axis = 0; axis < 3; ++axis) {
      const std::string axis_name(1, static_cast<char>('x' + axis));
      const int p = element.find(axis_name);
      if (p < 0) fail_at(name, element.line, "element 'vertex' has no property '" + axis_name + "'");
      if (element.properties[static_cast<std::size_t>(p)].is_list())
        fail_at(name, element.properties[static_cast<std::size_t>(p)].line,
                "property '" + axis_name + "' of element 'vertex' is a list, expected a scalar");
      plan.slots[static_cast<std::size_t>(p)] = static_cast<std::int8_t>(axis);
    }
  } else if (element.name == "face" || element.name == "tristrips") {
    plan.role = element.name == "face" ? Role::face : Role::tristrips;
    plan.index_list = find_index_list(element, name);
    plan.slots[static_cast<std::size_t>(plan.index_list)] = ElementPlan::kIndexList;
    if (plan.role == Role::tristrips && element.properties.size() > 1) {
      const Property& other = element.properties[plan.index_list == 0 ? 1 : 0];
      fail_at(name, other.line,
              "element 'tristrips' has property '" + other.name +
                  "'; only its vertex index list can be converted to triangles");
    }
  }

  bool has_list = false;
  std::uint64_t values = 0;  // the fewest values one instance holds
  for (std::size_t p = 0; p < element.properties.size(); ++p) {
    const Property& property = element.properties[p];
    ++values;
    if (!property.is_list()) {
      plan.min_binary_size += scalar_type_size(property.type);
      continue;
    }
    has_list = true;
    plan.min_binary_size += scalar_type_size(*property.count_type);
    if (plan.role == Role::face && plan.slots[p] == ElementPlan::kIndexList) {
      plan.min_binary_size += 3 * scalar_type_size(property.type);  // faces have 3 vertices or more
      values += 3;
    }
  }
  plan.fixed_size = has_list ? 0 : plan.min_binary_size;
  plan.min_ascii_size = 2 * values;  // a character and a separator per value
  return plan;
}

// Every declared count must fit in the bytes after the header, checked before anything is
// allocated or read: each instance takes at least its minimum size.
void check_counts_fit(const Layout& layout, std::uint64_t body_size, const std::string& name) {
  const bool ascii = layout.header.encoding == Encoding::ascii;
  // In ascii the last line needs no terminator.
  const std::uint64_t budget = body_size + (ascii ? 1 : 0);
  std::uint64_t used = 0;
  for (const ElementPlan& plan : layout.plans) {
    const std::uint64_t each = ascii ? plan.min_ascii_size : plan.min_binary_size;
    if (each == 0 || plan.element->count == 0) continue;
    const std::uint64_t left = budget - used;
    if (plan.element->count > left / each)
      fail_at(name, plan.element->line,
              "element '" + plan.element->name + "' declares " + std::to_string(plan.element->count) +
                  " instances of at least " + std::to_string(each) + " bytes each, but only " +
                  std::to_string(used < body_size ? body_size - used : 0) +
                  " bytes of data remain after the header" + (used > 0 ? " and the earlier elements" : ""));
    used += plan.element->count * each;
  }
}

std::vector<PropertySpec> kept_properties(const ElementPlan& plan) {
  std::vector<PropertySpec> specs;
  for (std::size_t p = 0; p < plan.element->properties.size(); ++p) {
    if (plan.slots[p] != ElementPlan::kOther) continue;
    const Property& property = plan.element->properties[p];
    specs.push_back(PropertySpec{property.name, property.type, property.count_type});
  }
  return specs;
}

void plan_layout(Layout& layout, std::string_view bytes, const std::string& name) {
  layout.header = parse_header(bytes, name);
  const std::vector<Element>& elements = layout.header.elements;
  layout.plans.reserve(elements.size());
  for (std::size_t e = 0; e < elements.size(); ++e) {
    layout.plans.push_back(plan_element(elements[e], name));
    const int index = static_cast<int>(e);
    switch (layout.plans.back().role) {
      case Role::vertex:
        layout.vertex = index;
        break;
      case Role::face:
        layout.face = index;
        break;
      case Role::tristrips:
        layout.strips = index;
        break;
      case Role::extra:
        break;
    }
  }
  check_counts_fit(layout, bytes.size() - layout.header.data_offset, name);

  MeshHeader& mesh = layout.mesh_header;
  mesh.source = name;
  mesh.comments = layout.header.comments;
  mesh.vertex_count = 0;
  mesh.face_count = 0;
  if (layout.vertex >= 0) {
    const ElementPlan& plan = layout.plans[static_cast<std::size_t>(layout.vertex)];
    if (plan.element->count > std::numeric_limits<std::uint32_t>::max())
      fail_at(name, plan.element->line, "more than 4294967295 vertices, the most a mesh can index");
    layout.vertex_count = static_cast<std::uint32_t>(plan.element->count);
    mesh.vertex_count = plan.element->count;
    mesh.vertex_properties = kept_properties(plan);
    const Property& x = plan.element->properties[static_cast<std::size_t>(plan.element->find("x"))];
    const Property& y = plan.element->properties[static_cast<std::size_t>(plan.element->find("y"))];
    const Property& z = plan.element->properties[static_cast<std::size_t>(plan.element->find("z"))];
    mesh.position_type = x.type;
    if (y.type != x.type || z.type != x.type)
      layout.warnings.push_back("vertex positions mix types (x " + std::string(scalar_type_name(x.type)) +
                                ", y " + std::string(scalar_type_name(y.type)) + ", z " +
                                std::string(scalar_type_name(z.type)) +
                                "): values are kept exactly, but the mesh's position type is x's");
  }
  if (layout.face >= 0) {
    const ElementPlan& plan = layout.plans[static_cast<std::size_t>(layout.face)];
    mesh.face_count = plan.element->count;
    mesh.face_properties = kept_properties(plan);
    if (layout.strips >= 0 && !mesh.face_properties.empty())
      fail_at(name, plan.element->line,
              "element 'face' has properties besides its vertex indices, which the triangles from element "
              "'tristrips' would lack");
  }
}

// ---------------------------------------------------------------------------------------
template <typename Values>
void read_element(Values& in, const Layout& layout, std::size_t e, MeshSink& sink, StripCounts& counts) {
  const ElementPlan& plan = layout.plans[e];
  switch (plan.role) {
    case Role::vertex:
      read_vertices(in, plan, sink);
      break;
    case Role::face:
      read_faces(in, plan, layout.vertex_count, sink);
      break;
    case Role::tristrips: {
      FaceRecord record;
      read_strips(in, plan, layout.vertex_count, counts, [&](const std::array<std::uint32_t, 3>& triangle) {
        record.vertices = triangle;
        sink.face(record);
      });
      break;
    }
    case Role::extra:
      sink.extra_element(read_extra(in, plan));
      break;
  }
}

template <typename Values>
void read_body(Values& in, Layout& layout, MeshSink& sink) {
  const std::size_t n = layout.plans.size();
  // Faces need the vertices first, and the header needs the number of triangles strips make,
  // so a file with strips, or with faces before vertices, is walked once to find where each
  // element starts (and to count triangles) before anything is delivered.
  bool locate = layout.strips >= 0;
  for (int e = 0; e < layout.vertex; ++e)
    if (layout.plans[static_cast<std::size_t>(e)].role != Role::extra) locate = true;

  std::vector<typename Values::State> starts;
  StripCounts counts;
  if (locate) {
    starts.reserve(n + 1);
    for (std::size_t e = 0; e < n; ++e) {
      starts.push_back(in.state());
      if (layout.plans[e].role == Role::tristrips) {
        read_strips(in, layout.plans[e], layout.vertex_count, counts,
                    [](const std::array<std::uint32_t, 3>&) {});
      } else {
        skip_element(in, layout.plans[e]);
      }
    }
    starts.push_back(in.state());
  }
  *layout.mesh_header.face_count += counts.triangles;
  if (layout.strips >= 0)
    layout.warnings.push_back("tristrips: " + std::to_string(counts.triangles) + " triangles from " +
                              std::to_string(counts.strips) + " strips, " +
                              std::to_string(counts.degenerate) + " degenerate triangles skipped");

  sink.begin(layout.mesh_header);
  for (const std::string& warning : layout.warnings) sink.warning(warning);
  StripCounts second;  // the delivering pass counts again; the totals are the same
  if (locate) {
    if (layout.vertex >= 0) {
      in.restore(starts[static_cast<std::size_t>(layout.vertex)]);
      read_element(in, layout, static_cast<std::size_t>(layout.vertex), sink, second);
    }
    for (std::size_t e = 0; e < n; ++e) {
      if (static_cast<int>(e) == layout.vertex) continue;
      in.restore(starts[e]);
      read_element(in, layout, e, sink, second);
    }
    in.restore(starts[n]);
  } else {
    for (std::size_t e = 0; e < n; ++e) read_element(in, layout, e, sink, second);
  }

  std::string trailing;
  if constexpr (kIsBinary<Values>) {
    if (in.remaining() > 0)
      trailing = std::to_string(in.remaining()) + " bytes after the last element (from byte " +
                 std::to_string(in.position()) + ") ignored";
  } else {
    if (const std::uint64_t line = in.first_nonblank_line(); line > 0)
      trailing = "text after the last element (from line " + std::to_string(line) + ") ignored";
  }
  if (!trailing.empty()) {
    layout.warnings.push_back(trailing);
    sink.warning(trailing);
  }
  sink.end();
}

}  // namespace

std::vector<std::string> read_ply(std::string_view bytes, const std::string& name, MeshSink& sink,
                                  PageReleaser* releaser) {
  Layout layout;
  plan_layout(layout, bytes, name);
  switch (layout.header.encoding) {
    case Encoding::ascii: {
      AsciiValues in(bytes, layout.header.data_offset, layout.header.line_count, name);
      in.set_releaser(releaser);
      read_body(in, layout, sink);
      break;
    }
    case Encoding::binary_little_endian: {
      BinaryValues<false> in(bytes, layout.header.data_offset, name);
      in.set_releaser(releaser);
      read_body(in, layout, sink);
      break;
    }
    case Encoding::binary_big_endian: {
      BinaryValues<true> in(bytes, layout.header.data_offset, name);
      in.set_releaser(releaser);
      read_body(in, layout, sink);
      break;
    }
  }
  return layout.warnings;
}

}  // namespace ps::io
