// The order in which a connectivity coder visits a mesh (its "compression order", which the
// reordering methods of dissertation chapter 9 use as a layout): the traversal encode_mesh runs,
// read back as input face and vertex indices instead of bits (the same encode_traversal).

#include "core/common/error.h"
#include "core/connectivity/connectivity.h"
#include "core/connectivity/degree_coder.h"
#include "core/connectivity/mesh_sections.h"
#include "core/halfedge/halfedge.h"

namespace ps {

using namespace connectivity;

CompressionOrder compression_order(const IndexedMesh& mesh, const ConnectivityOptions& options) {
  if (mesh.vertex_count() >= kNone || mesh.face_count() >= kNone)
    throw Error("connectivity: more than 2^32 - 2 vertices or faces cannot be coded");
  const auto position_count = static_cast<std::uint32_t>(mesh.vertex_count());
  const HalfEdgeMesh cut(mesh);
  const SurfaceComplex complex = complex_from_openmesh(cut.mesh());
  RangeEncoder encoder;  // the traversal sections write their labels; the bits are not kept
  const TraversalNumbering numbering{cut.cut_to_original(), cut.face_to_original(), position_count};
  const EncodedTraversal traversal = encode_traversal(encoder, complex, options, mesh.corner_count(), false, numbering);

  CompressionOrder order;
  // Vertices: decoded cut vertices by first reference, each mapped to its input position the
  // first time that position appears (later copies are stitched to it), then the rest.
  FaceCycles kept = traversal.faces;
  const std::vector<std::uint32_t> cut_order = renumber_by_first_reference(kept, complex.vertex_count);
  std::vector<bool> seen(position_count, false);
  for (const std::uint32_t c : cut_order) {
    const std::uint32_t v = cut.cut_to_original()[c];
    if (seen[v]) continue;
    seen[v] = true;
    order.vertices.push_back(v);
  }
  for (std::uint32_t v = 0; v < position_count; ++v)
    if (!seen[v]) order.vertices.push_back(v);
  sort_free_positions(mesh, options.geometry, order.vertices);

  order.faces.reserve(mesh.face_count());
  order.rotations.reserve(mesh.face_count());
  for (std::size_t f = 0; f < kept.count(); ++f) {
    order.faces.push_back(cut.face_to_original()[traversal.cut_face[f]]);
    order.rotations.push_back(traversal.rotation[f]);
  }
  for (const SetAsideFace& face : cut.set_aside()) {
    order.faces.push_back(face.face);
    order.rotations.push_back(0);
  }
  return order;
}

}  // namespace ps
