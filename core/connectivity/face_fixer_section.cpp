// The Face Fixer traversal section of the connectivity stream (dissertation chapter 3): the
// cut mesh's complex to labels and bits, and back, in encoder or decoder label order.

#include <stdexcept>

#include "core/connectivity/face_fixer.h"
#include "core/connectivity/label_coding.h"
#include "core/connectivity/mesh_sections.h"

namespace ps::connectivity {
namespace {

namespace ff = face_fixer;

std::vector<double> cumulative(std::span<const double> bits) {
  std::vector<double> sums(bits.size());
  double sum = 0;
  for (std::size_t i = 0; i < bits.size(); ++i) sums[i] = sum += bits[i];
  return sums;
}

}  // namespace

EncodedTraversal encode_face_fixer(RangeEncoder& encoder, const SurfaceComplex& complex, bool decoder_order,
                                   bool trace, TraversalNumbering numbering, bool quad_grids, std::uint8_t revision) {
  if (quad_grids && decoder_order) throw std::logic_error("face fixer: quad grids are coded in encoder order only");
  EncodedTraversal out;
  QuadGrids grids;
  if (quad_grids) grids = find_quad_grids(complex);
  const ff::Traversal traversal = ff::encode(complex, trace ? &out.trace : nullptr,
                                             ff::TraceNumbering{numbering.vertices, numbering.faces},
                                             quad_grids ? &grids : nullptr);
  const double before = encoder.bits_spent();
  const std::vector<double> bits = decoder_order ? write_face_fixer_labels_decoder_order(encoder, traversal.code, revision)
                                                 : write_face_fixer_labels(encoder, traversal.code, revision);
  out.label_bits = encoder.bits_spent() - before;
  out.step_bits = cumulative(bits);
  out.components = traversal.code.component_sizes.size();
  out.labels.reserve(traversal.code.labels.size());
  for (const ff::Label& label : traversal.code.labels) {
    out.labels.push_back(ff::label_name(label));
    out.holes += label.op == ff::Op::H;
    out.handles += label.op == ff::Op::M;
    out.splits += label.op == ff::Op::S;
    out.quad_grids += label.op == ff::Op::Q;
  }
  std::vector<std::uint32_t> cycle;
  for (std::size_t j = 0; j < traversal.face_order.size(); ++j) {
    const std::uint32_t face = traversal.face_order[j];
    const std::uint32_t start = traversal.face_start[j];
    cycle.clear();
    std::uint32_t rotation = 0;
    std::uint32_t h = start;
    do {
      if (h == complex.cell_start[face]) rotation = static_cast<std::uint32_t>(cycle.size());
      cycle.push_back(complex.origin[h]);
      h = complex.next[h];
    } while (h != start);
    out.faces.add(cycle);
    out.cut_face.push_back(face);
    out.rotation.push_back(rotation);
  }
  return out;
}

DecodedTraversal decode_face_fixer(RangeDecoder& decoder, bool decoder_order, const TraversalLimits& limits,
                                   const StreamPlace& place, bool trace, std::uint8_t revision) {
  DecodedTraversal out;
  const std::uint64_t max_labels = limits.corners + limits.faces + 1;
  const ff::DecodeLimits decode_limits{limits.corners, limits.faces, limits.corners};
  TraceObserver* observer = trace ? &out.trace : nullptr;
  ff::DecodedFaces decoded;
  if (!decoder_order) {
    FaceFixerLabels labels = read_face_fixer_labels(decoder, max_labels, place.source, place.offset, revision);
    ff::VectorLabelSource source(labels.labels, place.source);
    decoded = ff::decode(source, labels.component_sizes, decode_limits, observer);
    std::vector<double> reversed(labels.bits.rbegin(), labels.bits.rend());
    out.step_bits = cumulative(reversed);
  } else {
    const std::vector<std::uint32_t> sizes = read_component_sizes(decoder, max_labels, place.source, place.offset);
    DecoderOrderLabelSource source(decoder, place.source, place.offset, revision, sizes);
    decoded = ff::decode(source, sizes, decode_limits, observer);
    out.step_bits = cumulative(source.bits());
  }
  out.faces.offsets = std::move(decoded.offsets);
  out.faces.vertices = std::move(decoded.vertices);
  out.cut_vertex_count = decoded.vertex_count;
  return out;
}

}  // namespace ps::connectivity
